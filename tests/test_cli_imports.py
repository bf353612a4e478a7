"""Registering the CLI's commands (every ``suspkit`` start does) loads no
plotting, solver or design-chain module: those load when a command runs."""

import subprocess
import sys

import pytest

HEAVY = ("matplotlib", "numba", "pinocchio", "scipy", "suspkit.design.chain")


@pytest.mark.parametrize("module", ["suspkit.cli.main", "suspkit.cli.validate_cmd",
                                    "suspkit.cli.sweep_cmd", "suspkit.cli.design_cmd",
                                    "suspkit.cli.import_cmd", "suspkit.cli.simulate_cmd",
                                    "suspkit.cli.view_cmd"])
def test_command_module_loads_no_heavy_module(module):
    code = f"import sys, {module}; print(sorted(set({HEAVY!r}) & set(sys.modules)))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.strip() == "[]", f"{module} loads {done.stdout.strip()}"


def test_simulate_help_lists_the_model_variants():
    from suspkit.cli.simulate_cmd import VARIANT_HELP
    from suspkit.dynamics.model import VARIANTS

    assert VARIANT_HELP == ", ".join(VARIANTS)


@pytest.mark.parametrize("args", [["validate", "ecoprt_front.toml"],
                                  ["validate", "ecoprt.toml"],
                                  ["sweep", "ecoprt_front.toml", "--format", "csv"]])
def test_small_kinematics_job_loads_no_pinocchio_or_numba(args, tmp_path):
    """validate (a corner or a vehicle on corners) and a CSV sweep solve on the
    interpreted kernel from the topology's own joint numbering: Pinocchio (about
    0.25 s to import), numba and matplotlib stay unloaded."""
    from pathlib import Path

    hardpoints = Path(__file__).resolve().parents[1] / "hardpoints"
    argv = [args[0], str(hardpoints / args[1]), *args[2:]]
    if args[0] == "sweep":
        argv += ["--out", str(tmp_path / "out")]
    code = ("import sys, io, contextlib\n"
            "from suspkit.cli.main import main\n"
            f"sys.argv = ['suspkit', *{argv!r}]\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    try:\n        main()\n    except SystemExit as exit:\n"
            "        assert not exit.code, exit.code\n"
            "print(sorted({'numba', 'matplotlib', 'pinocchio', 'dask'} & set(sys.modules)))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, cwd=tmp_path)
    assert done.stdout.strip() == "[]", done.stdout
