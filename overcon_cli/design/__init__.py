"""The structural design procedure: enumeration of bondings, ground choices, certification of the
catalogue, and the RRRS checks that join the catalog's families with the numeric closure."""

__all__: list[str] = []
