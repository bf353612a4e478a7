"""The commands of the console script, in help order: name -> (module, summary).

The table is all that ``suspkit --help`` reads: a command's module (and with it
numpy, Pinocchio, numba, matplotlib or the study stack) is imported only when
that command runs or shows its own help. Each summary is the first paragraph
of the command function's docstring (``tests/test_cli_commands.py`` checks it).
"""

from __future__ import annotations

COMMANDS: dict[str, tuple[str, str]] = {
    "validate": ("validate_cmd", "Check a hardpoint, axle or vehicle file and print a summary."),
    "sweep": ("sweep_cmd",
              "Run kinematic sweeps of a corner or an axle file and write tables, plots and "
              "report.html."),
    "design": ("design_cmd",
               "Ride, roll, load transfer, rollover and understeer of a vehicle file."),
    "simulate": ("simulate_cmd", "Simulate a manoeuvre with the vehicle file's model."),
    "import": ("import_cmd", "Convert a SHARK point table or a CSV to a hardpoint TOML."),
    "view": ("view_cmd", "Open the 3-D viewer in the browser, or export it."),
    "sensitivity": ("sensitivity_cmd",
                    "Exact sensitivities of the sweep columns to the hardpoints."),
    "adjust": ("adjust_cmd", "Solve setup adjusters exactly to meet target values."),
    "study": ("study_cmd", "Run a design study (optimize, tolerance or doe)."),
    "compare": ("compare_cmd",
                "Overlay the bump sweeps of several corners, with their differences."),
    "loads": ("loads_cmd", "Static loads of a corner: member and pickup forces per load case."),
    "kc": ("kc_cmd",
           "Compliance steer and camber, wheel-center compliance over a bump sweep."),
}

SMALL_JOBS = frozenset({"validate", "design", "view", "loads", "kc", "compare", "adjust",
                        "simulate"})
"""Commands that solve a handful of kinematic states (a design point, a few
sweeps, one state per slider move; ``simulate``: each corner's design point and,
with ``--kinematics-table``, a 33-state bump sweep of each, about 100 states):
they run the kinematics kernel interpreted (:mod:`suspkit.linkage.backend`), so
nothing waits for numba to compile or load it (a first ``simulate`` compiles
only its vehicle model). ``sweep`` announces its own state count."""
