"""Which implementation of :mod:`suspkit.linkage.kernel` a solve runs.

The kernel is plain Python written for numba. Two ways to run it:

- **interpreted**: the functions as they are. Nothing to compile and numba is
  not even imported, so a small job (``suspkit validate``, a 51-state sweep,
  a design) answers at once; about 2 ms a state.
- **compiled**: numba-compiled copies, cached on disk (:mod:`suspkit.jit_cache`);
  about 20 us a state, after a one-time compile of about 35 s on 2 cores, or
  about 0.5 s to import numba and load the cache on later runs.

The process-wide choice is :func:`kernel`. The default (``auto``) is compiled,
the right choice for a script or a study, unless a command announced a small
job with :func:`expect_states` (fewer than :data:`INTERPRETED_BELOW` states), so
that a small job never waits for numba. ``SUSPKIT_KERNEL=compiled`` or
``=interpreted`` forces one. Both give the same results (the same operations in
the same order; ``tests/test_kernel.py`` checks them against each other).

The first compile in a cache folder prints one line on stderr saying what is
compiled, about how long it takes and where it is kept.
"""

from __future__ import annotations

import contextlib
import inspect
import os
import types

from suspkit.linkage import kernel as _source

MODES = ("auto", "compiled", "interpreted")
INTERPRETED_BELOW = 300
"""States of work below which the interpreted kernel is cheaper than importing
numba and loading the compiled one (about 0.5 s, or 2 ms a state interpreted)."""

COMPILE_SECONDS = 10
"""About how long the first compile takes on a quiet 2-core machine (measured 9 s; a
loaded one took 35 s: the note's second line says how long it took)."""

_expected: int | None = None
_compiled: types.SimpleNamespace | None = None


def _namespace(names: dict, first_use) -> types.SimpleNamespace:
    """A kernel implementation: the module's public names from ``names`` and the
    context its first call runs in."""
    return types.SimpleNamespace(**{k: v for k, v in names.items() if not k.startswith("__")},
                                 first_use=first_use)


_interpreted = _namespace(vars(_source), contextlib.nullcontext())


def mode(environ=os.environ) -> str:
    """``SUSPKIT_KERNEL``: auto (default), compiled or interpreted."""
    value = environ.get("SUSPKIT_KERNEL", "auto").strip().lower() or "auto"
    return value if value in MODES else "auto"


def expect_states(states: int | None) -> None:
    """Announce the states the running job will solve (None: unknown, compiled)."""
    global _expected
    _expected = states


def kernel(environ=os.environ):
    """The kernel implementation to use now: a namespace with the functions and
    constants of :mod:`suspkit.linkage.kernel`, and ``first_use``, a context to
    run a call in (it prints the compile note where a compile is due)."""
    chosen = mode(environ)
    if chosen == "interpreted" or (chosen == "auto" and _expected is not None
                                   and _expected < INTERPRETED_BELOW):
        return _interpreted
    return compiled()


def _functions() -> dict[str, types.FunctionType]:
    return {name: f for name, f in vars(_source).items()
            if inspect.isfunction(f) and f.__module__ == _source.__name__}


def compiled() -> types.SimpleNamespace:
    """numba-compiled copies of every kernel function (built once a process).

    Each copy is the same code object with its own globals, in which the other
    functions are the compiled copies, so a compiled function calls compiled
    callees; the kernel module itself stays plain Python."""
    global _compiled
    if _compiled is None:
        import numba

        from suspkit import jit_cache

        namespace = dict(vars(_source))
        for name, f in _functions().items():
            clone = types.FunctionType(f.__code__, namespace, name, f.__defaults__,
                                       f.__closure__)
            clone.__qualname__, clone.__module__ = f.__qualname__, f.__module__
            clone.__doc__ = f.__doc__
            namespace[name] = numba.njit(cache=jit_cache.ENABLED)(clone)
        _compiled = _namespace(namespace,
                               jit_cache.CompileNote("the kinematics kernels", COMPILE_SECONDS))
    return _compiled
