"""Plausibility warnings on the command line and ``--strict``.

A command hands its warnings (:mod:`suspkit.plausibility`) to :func:`report`:
with ``--strict`` the first one is an error (one line, exit 2); otherwise they
are held and printed, one line each (``warning: FILE: key: problem``), on
stderr when the command has succeeded (:func:`flush`, called by the entry
point), so that a failing command still prints exactly one line.
"""

from __future__ import annotations

import sys

import typer

from suspkit.errors import SuspkitInputError

STRICT_HELP = "Treat plausibility warnings (KPI, caster, motion ratio, roll center) as errors."
_pending: list[str] = []


def strict_option() -> bool:
    """The ``--strict`` option of validate, sweep, design and simulate."""
    return typer.Option(False, "--strict", help=STRICT_HELP)


def report(warnings, strict: bool) -> None:
    """Raise the first warning as an error with ``strict``, else hold them all."""
    if strict and warnings:
        first = warnings[0]
        raise SuspkitInputError(f"{first.message} (--strict)", source=first.source,
                                key=first.key)
    _pending.extend(str(w) for w in warnings)


def flush() -> None:
    """Print the held warnings on stderr (after a successful command)."""
    for line in dict.fromkeys(_pending):
        print(f"warning: {line}", file=sys.stderr)
    _pending.clear()


def discard() -> None:
    """Drop the held warnings (the command failed: its error is the one line)."""
    _pending.clear()
