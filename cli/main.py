"""The ``suspkit`` console script: a thin Typer layer over the library.

Each command lives in its own module with a ``register(app)`` function. A
:class:`~suspkit.errors.SuspkitInputError` raised anywhere below becomes one
line on stderr and exit code 2, never a traceback.
"""

from __future__ import annotations

import sys

import typer

from suspkit.cli import strict
from suspkit.errors import SuspkitInputError, one_line

app = typer.Typer(
    name="suspkit",
    help="Suspension kinematics and vehicle-design workbench.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


@app.callback()
def _root() -> None:
    """Suspension kinematics and vehicle-design workbench."""


def _register_commands() -> None:
    from suspkit.cli import commands

    for module in commands.MODULES:
        module.register(app)


def main() -> None:
    """Entry point: run the app. A user error (bad file, bad value, unknown
    option, missing argument) becomes one line on stderr and exit code 2."""
    _register_commands()
    strict.discard()
    try:
        code = app(standalone_mode=False)
    except SuspkitInputError as err:
        _fail(str(err))
    except (typer.Abort, KeyboardInterrupt):
        print("aborted", file=sys.stderr)
        sys.exit(130)
    except Exception as err:
        if not _is_usage_error(err):
            raise
        ctx = getattr(err, "ctx", None)
        if ctx is not None and type(err).__name__ == "NoArgsIsHelpError":
            print(ctx.get_help())
            sys.exit(2)
        prefix = f"{ctx.command_path}: " if ctx is not None else ""
        _fail(prefix + err.format_message(), getattr(err, "exit_code", 2))
    strict.flush()
    sys.exit(code if isinstance(code, int) else 0)


def _is_usage_error(err: Exception) -> bool:
    """Click's usage and parameter errors (Typer vendors Click, so its classes
    are matched by their interface rather than imported)."""
    return hasattr(err, "format_message") and hasattr(err, "exit_code")


def _fail(message: str, code: int = 2) -> None:
    strict.discard()          # a failed command prints its one error line only
    print(f"error: {one_line(message)}", file=sys.stderr)
    sys.exit(code)
