"""Where numba caches the compiled code, and the options every compiled function of
suspkit takes (:data:`JIT`, which reads :data:`ENABLED`); imported before any function
is compiled. A module of its own below every package that compiles (the kinematics
kernel, the struts, the vehicle models). :class:`CompileNote` says when a first
compile is under way.

The cache lives in a per-user folder, never beside the sources (which a system
or shared install cannot write): ``$NUMBA_CACHE_DIR`` when set, else
``$XDG_CACHE_HOME/suspkit/numba``, else ``~/.cache/suspkit/numba``, in a
subfolder named by a hash of every suspkit module that uses numba. numba itself
invalidates a function's entry when its own source file changes (it stores a
hash of the file); the subfolder also invalidates everything when any jitted
module changes, since a function compiled with an inlined callee from another
file would otherwise keep the old callee. Where no such folder can be created
and written, the code is compiled on each run without a cache; it never fails.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import sys
import time
from pathlib import Path

import numba

from suspkit.userdirs import cache_home, writable_dir

PACKAGE_DIR = Path(__file__).resolve().parent


def sources_key(package_dir: Path = PACKAGE_DIR) -> str:
    """A short hash of the path and content of every ``.py`` file under
    ``package_dir`` that mentions numba (the jitted modules)."""
    digest = hashlib.sha256(numba.__version__.encode())
    for path in sorted(package_dir.rglob("*.py")):
        with contextlib.suppress(OSError):
            data = path.read_bytes()
            if b"numba" in data:
                digest.update(str(path.relative_to(package_dir)).encode() + b"\0" + data)
    return digest.hexdigest()[:16]


def base_dir(environ=os.environ) -> Path | None:
    """The user cache folder for compiled code (see module doc), None without a home."""
    if environ.get("NUMBA_CACHE_DIR"):
        return Path(environ["NUMBA_CACHE_DIR"])
    home = cache_home(environ)
    return None if home is None else home / "numba"


def cache_dir(environ=os.environ, package_dir: Path = PACKAGE_DIR) -> Path | None:
    """The folder numba caches into, or None (no writable user cache: no cache)."""
    base = base_dir(environ)
    if base is None:
        return None
    folder = base / sources_key(package_dir)
    return folder if writable_dir(folder) else None


CACHE_DIR = cache_dir()
ENABLED = CACHE_DIR is not None
if ENABLED:
    numba.config.CACHE_DIR = str(CACHE_DIR)

# LLVM fast-math flags for the compiled model: fused multiply-add, reciprocals and fast
# approximations, but NaN and infinity kept (NaN marks "speed free" and missing events)
# and no reassociation: with it, code compiled in this process and the same code loaded
# from the cache rounded differently (one ulp in two derivatives), which the adaptive
# integrator carried to 1e-3 of a tire force between a first and a second run.
FAST_MATH = {"nsz", "arcp", "contract", "afn"}
# Options of every compiled function of the model: cached on disk in the user's cache
# (this module, no cache where none is writable), fast-math as above, and
# numpy's error model (a float division by zero gives inf/NaN instead of a Python
# exception: no zero test before every division, which lets LLVM vectorise the loops).
JIT = {"cache": ENABLED, "fastmath": FAST_MATH, "error_model": "numpy"}


class CompileNote:
    """A context to run the first call of some compiled code in: where no cache
    holds that code yet, it says so on stderr before (what, about how long,
    where it is kept) and after (how long it took), once. A marker file in the
    cache folder (named after ``what``) records a finished compile; the folder
    is keyed by the jitted sources (:func:`sources_key`), so a change of code
    says it again."""

    def __init__(self, what: str, seconds: float, cache_dir: Path | None = None):
        self.what, self.seconds = what, seconds
        folder = CACHE_DIR if cache_dir is None else cache_dir
        self.marker = (None if folder is None
                       else folder / (what.replace(" ", "-") + ".compiled"))
        self.pending = self.marker is None or not self.marker.exists()
        self.started = 0.0

    def __enter__(self):
        if self.pending:
            where = ("no writable cache folder: compiled on every run" if self.marker is None
                     else f"cached in {self.marker.parent}")
            print(f"suspkit: compiling {self.what} once (about {self.seconds:.0f} s; {where})",
                  file=sys.stderr, flush=True)
            self.started = time.perf_counter()
        return self

    def __exit__(self, kind, value, traceback):
        if self.pending and kind is None:
            self.pending = False
            print(f"suspkit: {self.what} compiled in {time.perf_counter() - self.started:.0f} s",
                  file=sys.stderr, flush=True)
            if self.marker is not None:
                with contextlib.suppress(OSError):
                    self.marker.write_text("compiled\n")
        return False
