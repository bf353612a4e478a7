"""Per-user folders suspkit writes to, and the quiet fallbacks where they cannot be
written (a shared or read-only home, a service account, a sandbox).

Nothing here imports more than the standard library: the CLI calls it at start.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def writable_dir(path: Path) -> bool:
    """Create ``path`` if needed and check that a file can be written in it."""
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=path):
            pass
    except OSError:
        return False
    return True


def cache_home(environ=os.environ) -> Path | None:
    """``$XDG_CACHE_HOME/suspkit``, else ``~/.cache/suspkit``; None without a home."""
    if environ.get("XDG_CACHE_HOME"):
        return Path(environ["XDG_CACHE_HOME"]) / "suspkit"
    try:
        return Path.home() / ".cache" / "suspkit"
    except (RuntimeError, KeyError):
        return None


def matplotlib_config_dir(environ=os.environ) -> Path:
    """The folder matplotlib would use for its configuration and font cache
    (``$MPLCONFIGDIR``, ``$XDG_CONFIG_HOME/matplotlib``, ``~/.config/matplotlib``)."""
    if environ.get("MPLCONFIGDIR"):
        return Path(environ["MPLCONFIGDIR"])
    if environ.get("XDG_CONFIG_HOME"):
        return Path(environ["XDG_CONFIG_HOME"]) / "matplotlib"
    return Path.home() / ".config" / "matplotlib"


def quiet_matplotlib(environ=os.environ) -> None:
    """Where matplotlib's own folder cannot be written, point ``MPLCONFIGDIR`` at
    suspkit's cache (else a temporary folder) before matplotlib loads, instead of
    letting it print a multi-line warning on every run that draws a figure."""
    try:
        if writable_dir(matplotlib_config_dir(environ)):
            return
    except RuntimeError:           # no home folder at all
        pass
    home = cache_home(environ)
    if home is not None and writable_dir(home / "matplotlib"):
        environ["MPLCONFIGDIR"] = str(home / "matplotlib")
    else:
        environ["MPLCONFIGDIR"] = tempfile.mkdtemp(prefix="suspkit-matplotlib-")
