"""The layout of each command's output: result objects in, :class:`~overcon_cli.output.report.Report` out.

One module per command family: :mod:`.catalog` (``catalog list | show | validate``),
:mod:`.mobility` (``mobility``), :mod:`.enumeration` (``enumerate``), :mod:`.show` (``show`` of a
bonding), :mod:`.example` (``show`` of a Table 9 example), :mod:`.verify` (``verify``) and
:mod:`.check_rrrs` (``check-rrrs``). The JSON record
always comes from the results' own ``to_record()``; these modules decide only the tables people
read.
"""

from overcon_cli.output.views.catalog import catalog_entry, catalog_list, catalog_validation
from overcon_cli.output.views.check_rrrs import TraceFile, add_check, check_writer, small_trace
from overcon_cli.output.views.enumeration import bonding_record, comparison_lines, enumeration
from overcon_cli.output.views.example import example_detail
from overcon_cli.output.views.mobility import design_step
from overcon_cli.output.views.show import bonding_detail
from overcon_cli.output.views.verify import add_verdict, verification_writer

__all__ = [
    "TraceFile",
    "add_check",
    "add_verdict",
    "bonding_detail",
    "bonding_record",
    "catalog_entry",
    "catalog_list",
    "catalog_validation",
    "check_writer",
    "comparison_lines",
    "design_step",
    "enumeration",
    "example_detail",
    "small_trace",
    "verification_writer",
]
