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


def _loaded_after(args: list[str], tmp_path, names) -> list[str]:
    """Which of the modules ``names`` a ``suspkit`` run of ``args`` (file names
    in hardpoints/) has loaded when it ends."""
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
            f"print(sorted(m for m in sys.modules if m in {set(names)!r}))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, cwd=tmp_path)
    return eval(done.stdout.strip())


@pytest.mark.parametrize("args", [["validate", "ecoprt_front.toml"],
                                  ["validate", "ecoprt.toml"],
                                  ["sweep", "ecoprt_front.toml", "--format", "csv"]])
def test_small_kinematics_job_loads_no_pinocchio_or_numba(args, tmp_path):
    """validate (a corner or a vehicle on corners) and a CSV sweep solve on the
    interpreted kernel from the topology's own joint numbering: Pinocchio (about
    0.25 s to import), numba and matplotlib stay unloaded."""
    assert _loaded_after(args, tmp_path, ("numba", "matplotlib", "pinocchio", "dask")) == []


def test_corner_validate_loads_no_vehicle_or_axle_stack(tmp_path):
    """``suspkit validate`` of a corner file tells the file's kind from its keys
    (:mod:`suspkit.file_kinds`) and loads neither the vehicle reader and its
    strut and truck modules nor the dependent axle's mechanism."""
    vehicle_stack = ("suspkit.vehicle", "suspkit.struts", "suspkit.struts.truck",
                     "suspkit.struts.suspension", "suspkit.hydropneumatic",
                     "suspkit.linkage.dependent", "suspkit.linkage.axle_templates",
                     "suspkit.design.kinematics")
    assert _loaded_after(["validate", "ecoprt_front.toml"], tmp_path, vehicle_stack) == []
    assert "suspkit.vehicle" in _loaded_after(["validate", "ecoprt.toml"], tmp_path,
                                              vehicle_stack)


def test_help_reads_no_package_metadata():
    """``suspkit --help`` does not import importlib.metadata (tens of ms): only
    ``--version`` reads the installed version."""
    code = ("import sys, io, contextlib\n"
            "from suspkit.cli.main import main\n"
            "sys.argv = ['suspkit', '--help']\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    try:\n        main()\n    except SystemExit:\n        pass\n"
            "print('importlib.metadata' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.strip() == "False", done.stderr
