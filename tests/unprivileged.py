"""Run a command as a process that honours file permissions (CI runs as root,
which ignores them): the ``nobody`` user where it can reach this interpreter,
else root without the capabilities that bypass permissions."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

NOBODY = ["setpriv", "--reuid", "65534", "--regid", "65534", "--clear-groups"]
NO_DAC = ["setpriv", "--bounding-set", "-dac_override,-dac_read_search,-fowner"]
ROOT = Path(__file__).resolve().parents[1]


def _works(prefix: list[str], cwd: Path) -> bool:
    try:
        done = subprocess.run([*prefix, sys.executable, "-c", "import numba, suspkit"],
                              cwd=cwd, capture_output=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return done.returncode == 0


def unprivileged(cwd: Path = Path("/")) -> tuple[list[str], bool]:
    """(command prefix, whether it runs as nobody); skips the test where no such
    process can be made."""
    if os.geteuid() != 0:
        return [], False
    if shutil.which("setpriv"):
        if _works(NOBODY, cwd):
            return NOBODY, True
        if _works(NO_DAC, cwd):
            return NO_DAC, False
    pytest.skip("cannot drop privileges (setpriv)")


def run_suspkit(args: list, *, cwd: Path, env: dict | None = None,
                timeout: float = 300) -> subprocess.CompletedProcess:
    """``suspkit *args`` in a process that honours file permissions."""
    prefix, _ = unprivileged(cwd)
    code = "import sys; from suspkit.cli.main import main; sys.argv[0] = 'suspkit'; main()"
    return subprocess.run([*prefix, sys.executable, "-c", code, *map(str, args)], cwd=cwd,
                          env=env, capture_output=True, text=True, timeout=timeout)
