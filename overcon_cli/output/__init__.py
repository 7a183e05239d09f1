"""Output: tables and machine formats for the results, exports, pictures and simulator models.

Only :mod:`overcon_cli.output.render` (rich) and :mod:`overcon_cli.cli` (click) touch a terminal
library; every other module here writes plain text or files.
"""
