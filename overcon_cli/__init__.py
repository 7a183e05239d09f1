"""overcon: structural synthesis of overconstrained parallel manipulators (general constraint one).

Implements the structural design procedure of "Structural design of parallel manipulators with
general constraint one" (Mechanism and Machine Theory, 2010): the catalog of its tables, the
mobility formulas (Eqs. 27-34), the enumeration of structural bondings in subspace lambda = 5, the
RRRS loop closure (Eqs. 7-26) and a numeric certification of mobility.
"""

__version__ = "0.1.0"
