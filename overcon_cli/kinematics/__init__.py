"""Numeric kinematics: screws, loop geometry, certification of mobility, the RRRS closure.

Pure functions on numpy arrays; imports only :mod:`overcon_cli.model`.
"""

__all__: list[str] = []
