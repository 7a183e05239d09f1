"""overcon: structural synthesis of overconstrained parallel manipulators (general constraint one).

Implements the structural design procedure of "Structural design of parallel manipulators with
general constraint one" (Mechanism and Machine Theory, 2010): the catalog of its tables, the
mobility formulas (Eqs. 27-34), the enumeration of structural bondings in subspace lambda = 5, the
RRRS loop closure (Eqs. 7-26) and a numeric certification of mobility.

Layers, each importing only the ones below it::

    cli         parse options, call the core, render (click)
    output      reports, tables and machine formats, exports, pictures (rich in render only)
    design      enumeration, ground choices, certification of bondings, RRRS checks
    data        the validated catalog and the users' parameter files (YAML)
    kinematics  screws, loop geometry, certification, the RRRS closure (numpy)
    model       blocks, loops, graphs, notation, mobility formulas, errors
"""

__version__ = "0.2.0"
