"""The list of command modules the console script registers, in help order."""

from suspkit.cli import (
    design_cmd,
    import_cmd,
    sensitivity_cmd,
    simulate_cmd,
    sweep_cmd,
    validate_cmd,
    view_cmd,
)

MODULES = [validate_cmd, sweep_cmd, design_cmd, simulate_cmd, import_cmd, view_cmd,
           sensitivity_cmd]
