"""The console script's command table: what ``suspkit --help`` lists without
importing a command module, and that it matches the commands themselves."""

from __future__ import annotations

import importlib
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import typer
from typer.core import TyperCommand

from suspkit.cli.app import load_command
from suspkit.cli.commands import COMMANDS

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", COMMANDS)
def test_the_table_names_each_commands_module_and_summary(name):
    module_name, summary = COMMANDS[name]
    module = importlib.import_module(f"suspkit.cli.{module_name}")
    app = typer.Typer()
    module.register(app)
    (info,) = app.registered_commands
    assert info.name == name
    first_paragraph = " ".join(info.callback.__doc__.split("\n\n")[0].split())
    assert first_paragraph.startswith(summary.rstrip("."))
    command = load_command(name)
    assert isinstance(command, TyperCommand) and command.name == name


def test_help_lists_every_command_and_loads_none():
    code = ("import sys, io, contextlib\n"
            "from suspkit.cli.main import main\n"
            "sys.argv = ['suspkit', '--help']\n"
            "out = io.StringIO()\n"
            "with contextlib.redirect_stdout(out):\n"
            "    try:\n        main()\n    except SystemExit:\n        pass\n"
            "loaded = sorted(m for m in sys.modules if m.startswith('suspkit.cli.')"
            " and m.endswith('_cmd'))\n"
            "heavy = sorted({'numba', 'scipy', 'matplotlib', 'pinocchio', 'dask'}"
            " & set(sys.modules))\n"
            "print(loaded, heavy)\n"
            "print(out.getvalue())\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, env=dict(os.environ, COLUMNS="100"))
    first, _, listing = done.stdout.partition("\n")
    assert first == "[] []"
    for name, (_, summary) in COMMANDS.items():
        assert f" {name} " in listing
        assert summary.split()[0] in listing


def test_help_texts_show_table_names_and_no_flag_types(capsys):
    from cli_run import run_cli

    result = run_cli(capsys, "kc", "--help")
    assert result.code == 0
    assert "[bushings]" in result.stdout
    assert "<bool>" not in result.stdout
    result = run_cli(capsys, "loads", "--help")
    assert "[cases.NAME]" in result.stdout
    assert "<bool>" not in result.stdout
    assert "out/<file" in result.stdout
    assert result.stdout.count("-50:50") == 1          # the default said once


def test_version(capsys):
    from cli_run import run_cli

    result = run_cli(capsys, "--version")
    assert result.code == 0
    assert result.stdout.startswith("suspkit ")


SLOW_START = """
import importlib.abc, sys, time
class SlowLinkage(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name == "suspkit.linkage":          # the solver stack: start-up's long part
            print("loading", flush=True)
            time.sleep(60)
        return None
sys.meta_path.insert(0, SlowLinkage())
sys.argv[0] = "suspkit"
from suspkit.cli.main import main
main()
"""


def test_ctrl_c_during_start_up_is_one_line_and_exit_130(tmp_path):
    """SIGINT while the command's modules are still loading (held there by an
    import hook, so the signal lands in start-up on any machine): one line on
    stderr, exit 130, no traceback."""
    process = subprocess.Popen(
        [sys.executable, "-c", SLOW_START, "sweep", str(ROOT / "hardpoints" / "ecoprt_front.toml"),
         "--format", "csv", "--out", str(tmp_path / "out")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert process.stdout.readline().strip() == "loading"
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=120)
    assert process.returncode == 130, err
    assert err.strip().splitlines() == ["aborted"], err
    assert not (tmp_path / "out").exists()


def test_a_commands_kernel_choice_ends_with_it(capsys, tmp_path):
    """A small job runs the interpreted kernel; the next solve of the same
    process (a script, a study) is compiled again."""
    from cli_run import run_cli

    from suspkit.linkage import backend

    result = run_cli(capsys, "validate", ROOT / "hardpoints" / "ecoprt_front.toml")
    assert result.code == 0, result.output
    assert backend._expected is None
    result = run_cli(capsys, "sweep", ROOT / "hardpoints" / "ecoprt_front.toml", "--format", "csv",
                     "--out", tmp_path)
    assert result.code == 0, result.output
    assert backend._expected is None
