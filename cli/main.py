"""The ``suspkit`` console script: a thin Typer layer over the library.

Each command lives in its own module with a ``register(app)`` function, loaded
only when that command runs (:mod:`suspkit.cli.app`). A
:class:`~suspkit.errors.SuspkitInputError` raised anywhere below becomes one
line on stderr and exit code 2, never a traceback; Ctrl-C at any moment,
start-up included, is one line (``aborted``) and exit code 130.
"""

from __future__ import annotations

import sys

CTRL_C = 130
"""The exit code of a run stopped by Ctrl-C (128 + SIGINT), as shells use."""


def main() -> None:
    """Entry point: run the app. A user error (bad file, bad value, unknown
    option, missing argument) becomes one line on stderr and exit code 2."""
    try:
        import warnings

        from suspkit.cli import strict
        from suspkit.userdirs import quiet_matplotlib

        quiet_matplotlib()
        strict.discard()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", RuntimeWarning)
            try:
                code = _run()
            except SystemExit as stop:
                if stop.code in (0, None):
                    _report_warnings(caught)
                raise
        _report_warnings(caught)
    except KeyboardInterrupt:
        _aborted()
    sys.exit(code)


def _aborted() -> None:
    print("aborted", file=sys.stderr)
    sys.exit(CTRL_C)


def _report_warnings(caught: list) -> None:
    """numpy's floating-point warnings of a run that succeeded, one line each (a run
    that fails reports only its error: one line)."""
    for text in dict.fromkeys(f"{w.category.__name__}: {w.message}" for w in caught):
        print(f"warning: {text}", file=sys.stderr)


def _run() -> int:
    """One command; the kernel choice it announced ends with it (a script or a
    test that runs several commands in one process starts each afresh)."""
    try:
        return _command()
    finally:
        backend = sys.modules.get("suspkit.linkage.backend")
        if backend is not None:
            backend.expect_states(None)


def _command() -> int:
    import typer

    from suspkit.cli import strict
    from suspkit.cli.app import app
    from suspkit.errors import SuspkitInputError

    try:
        code = app(standalone_mode=False)
    except SuspkitInputError as err:
        _fail(str(err))
    except typer.Abort:
        _aborted()
    except Exception as err:
        if not _is_usage_error(err):
            raise
        ctx = getattr(err, "ctx", None)
        if ctx is not None and type(err).__name__ == "NoArgsIsHelpError":
            print(ctx.get_help())
            sys.exit(2)
        prefix = f"{ctx.command_path}: " if ctx is not None else ""
        _fail(prefix + err.format_message(), getattr(err, "exit_code", 2))
    if code == CTRL_C:        # Typer turns a Ctrl-C inside a command into this code, silently
        _aborted()            # (a command that reports its own stop calls sys.exit(130))
    strict.flush()
    return code if isinstance(code, int) else 0


def _is_usage_error(err: Exception) -> bool:
    """Click's usage and parameter errors (Typer vendors Click, so its classes
    are matched by their interface rather than imported)."""
    return hasattr(err, "format_message") and hasattr(err, "exit_code")


def _fail(message: str, code: int = 2) -> None:
    from suspkit.cli import strict
    from suspkit.errors import one_line

    strict.discard()          # a failed command prints its one error line only
    print(f"error: {one_line(message)}", file=sys.stderr)
    sys.exit(code)
