"""The Typer application behind the console script, with lazily loaded commands.

The root group knows each command's name and summary from
:data:`suspkit.cli.commands.COMMANDS`; a command's module is imported when it
is invoked (or asked for its own ``--help``), never for the command list. Help
texts are shown as written: every command's help is escaped for rich
(:func:`literal`), so that ``[bushings]`` or ``[cases.NAME]`` stays visible, and
a flag shows no ``<bool>`` type (Typer's parameter classes are patched here for
that one display method, this process only).
"""

from __future__ import annotations

import importlib

import typer
from typer.core import TyperArgument, TyperCommand, TyperGroup, TyperOption

from suspkit.cli.commands import COMMANDS, SMALL_JOBS

MARKUP = "rich"
"""Typer's help mode: rich panels; every help text is escaped (:func:`literal`),
so it shows as written."""


def load_command(name: str) -> TyperCommand:
    """The Click command ``name``, built from its module's ``register`` (a small
    job's command also picks the interpreted kinematics kernel)."""
    module_name, _ = COMMANDS[name]
    if name in SMALL_JOBS:
        from suspkit.linkage import backend

        backend.expect_states(1)
    module = importlib.import_module(f"suspkit.cli.{module_name}")
    sub = typer.Typer(rich_markup_mode=MARKUP, add_completion=False,
                      pretty_exceptions_enable=False)
    module.register(sub)
    return literal(typer.main.get_command(sub))


def literal(command: TyperCommand) -> TyperCommand:
    """The command with its help texts shown as written (rich markup escaped) and
    each default stated once: an option whose help says its default does not
    also get Typer's ``[default: ...]``."""
    from rich.markup import escape

    if command.help:
        command.help = escape(command.help)
    for param in command.params:
        text = getattr(param, "help", None)
        if text:
            param.help = escape(text)
            if "default" in text.lower():
                param.show_default = False
    return command


def _no_type_for_flags(display_type_rich):
    """Typer shows a type beside every parameter (``--force <bool>``, ``FILE <path>``);
    a flag takes no value and a named argument says what it is: show none for them."""
    def shown(self, ctx):
        if getattr(self, "is_flag", False) or (isinstance(self, TyperArgument)
                                               and self.metavar is not None):
            return None
        return display_type_rich(self, ctx)
    return shown


for _cls in (TyperOption, TyperArgument):
    _cls.display_type_rich = _no_type_for_flags(_cls.display_type_rich)


class LazyGroup(TyperGroup):
    """The root group: lists every command from the table, loads one on use."""

    def list_commands(self, ctx) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx, cmd_name: str) -> TyperCommand | None:
        if cmd_name not in COMMANDS:
            return None
        if getattr(ctx, "_suspkit_listing", False):
            return TyperCommand(cmd_name, help=COMMANDS[cmd_name][1])
        if cmd_name not in self.commands:
            self.commands[cmd_name] = load_command(cmd_name)
        return self.commands[cmd_name]

    def format_help(self, ctx, formatter) -> None:
        """The root's help: only the summaries are needed, no module is loaded."""
        ctx._suspkit_listing = True      # type: ignore[attr-defined]
        try:
            super().format_help(ctx, formatter)
        finally:
            ctx._suspkit_listing = False  # type: ignore[attr-defined]


def suspkit_version() -> str:
    """The installed distribution's version (the source tree's when not installed)."""
    from importlib.metadata import PackageNotFoundError, version  # tens of ms: --version only

    try:
        return version("suspkit")
    except PackageNotFoundError:
        return "unknown (not installed)"


def _print_version(value: bool) -> None:
    if value:
        print(f"suspkit {suspkit_version()}")
        raise typer.Exit()


app = typer.Typer(
    name="suspkit",
    cls=LazyGroup,
    help="Suspension kinematics and vehicle-design workbench.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=MARKUP,
)


@app.callback()
def _root(
    show_version: bool = typer.Option(False, "--version", callback=_print_version,
                                      is_eager=True, help="Print the version and exit."),
) -> None:
    """Suspension kinematics and vehicle-design workbench."""
