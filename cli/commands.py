"""The list of command modules the console script registers, in help order."""

from suspkit.cli import (
    adjust_cmd,
    compare_cmd,
    design_cmd,
    import_cmd,
    kc_cmd,
    loads_cmd,
    sensitivity_cmd,
    simulate_cmd,
    study_cmd,
    sweep_cmd,
    validate_cmd,
    view_cmd,
)

MODULES = [validate_cmd, sweep_cmd, design_cmd, simulate_cmd, import_cmd, view_cmd,
           sensitivity_cmd, adjust_cmd, study_cmd, compare_cmd, loads_cmd, kc_cmd]
