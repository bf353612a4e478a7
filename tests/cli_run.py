"""Run the ``suspkit`` console script in-process, exactly as the installed entry
point does (``suspkit.cli.main:main``), capturing exit code, stdout and stderr."""

from __future__ import annotations

import sys
from dataclasses import dataclass


@dataclass
class CliResult:
    code: int
    stdout: str
    stderr: str

    @property
    def output(self) -> str:
        return self.stdout + self.stderr


def run_cli(capsys, *args) -> CliResult:
    """``suspkit *args`` through ``main()``."""
    from suspkit.cli import main as cli_main

    argv = sys.argv
    sys.argv = ["suspkit", *map(str, args)]
    code = 0
    try:
        cli_main.main()
    except SystemExit as stop:
        code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
    finally:
        sys.argv = argv
    captured = capsys.readouterr()
    return CliResult(code, captured.out, captured.err)
