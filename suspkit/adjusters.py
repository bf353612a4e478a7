"""The ``[adjusters.NAME]`` tables of a hardpoint file: the adjuster kinds,
where each acts, and the table reader that checks them (at load, by
:func:`suspkit.hardpoints.corner_from_dict`, so ``validate`` refuses an
unknown kind); the corner holds them typed (``corner.adjusters``). Light:
below :mod:`suspkit.hardpoints`, no solver imports. Frame: the left corner file's (ISO,
mm); ``direction`` a unit vector, default outboard +y."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.validation import Reader

if TYPE_CHECKING:
    from suspkit.hardpoints import Corner

#: the adjuster kinds; where each acts on a corner is its template's
#: (:func:`places`)
KINDS = ("shim", "length", "mount", "ride_height")
DEFAULT_RANGE_MM = (-30.0, 30.0)
ADJUSTER_KEYS = ("kind", "at", "direction", "pitch_mm", "range_mm", "end")
#: the end of a two-force link a ``length`` adjuster moves along the link
LINK_ENDS = ("outer", "inner")


@dataclass(frozen=True)
class Adjuster:
    """One setup adjuster (see the module docstring); ``direction`` a unit
    vector in the left corner's frame (shim, mount), ``range_mm`` the values
    it can take; ``end`` (length): ``outer`` (default) lengthens the link
    at its ball end, ``inner`` slides its inner pickup (a chassis bracket,
    the rack end) along it, + = toward the outer end, its length kept."""

    name: str
    kind: str
    at: str
    direction: tuple[float, float, float] = (0.0, 1.0, 0.0)
    pitch_mm: float | None = None
    range_mm: tuple[float, float] = DEFAULT_RANGE_MM
    end: str = "outer"

    def to_table(self) -> dict:
        """The ``[adjusters.NAME]`` table of this adjuster (its file form)."""
        table = {"kind": self.kind, "at": self.at}
        if self.direction != (0.0, 1.0, 0.0):
            table["direction"] = [float(c) for c in self.direction]
        if self.pitch_mm is not None:
            table["pitch_mm"] = float(self.pitch_mm)
        if tuple(self.range_mm) != DEFAULT_RANGE_MM:
            table["range_mm"] = [float(v) for v in self.range_mm]
        if self.end != "outer":
            table["end"] = self.end
        return table

    def turns(self, value_mm: float) -> float | None:
        """Thread turns for ``value_mm`` (None without a pitch)."""
        return None if self.pitch_mm is None else value_mm / self.pitch_mm


def places(corner: Corner, kind: str) -> tuple[str, ...]:
    """Where an adjuster of ``kind`` may act on ``corner``: its template's
    (:meth:`~suspkit.suspension_types.SuspensionType.adjuster_places`): the
    ball joints and arms a shim moves, the two-force links, the chassis ball
    mounts, the spring."""
    return corner.kind.adjuster_places(corner.points, corner.steered)[kind]


def _no_place(corner: Corner, kind: str) -> str:
    return f"a {corner.type} corner has no place for a {kind} adjuster"


def check_adjuster(corner: Corner, adjuster: Adjuster, source: str | None = None,
                   key: str | None = None) -> Adjuster:
    """Raise an input error when the adjuster does not fit the corner."""
    where = {"source": source or corner.source, "key": key or f"adjusters.{adjuster.name}"}
    if adjuster.kind not in KINDS:
        raise SuspkitInputError(f"unknown adjuster kind {adjuster.kind!r} "
                                f"(one of {', '.join(KINDS)})", **where)
    allowed = places(corner, adjuster.kind)
    if not allowed:
        raise SuspkitInputError(_no_place(corner, adjuster.kind), **where)
    if adjuster.at not in allowed:
        raise SuspkitInputError(f"a {adjuster.kind} adjuster acts at one of "
                                f"{', '.join(allowed)}, got {adjuster.at!r}", **where)
    if adjuster.end not in LINK_ENDS or (adjuster.end != "outer" and adjuster.kind != "length"):
        raise SuspkitInputError(f"end must be one of {', '.join(LINK_ENDS)} (length adjusters "
                                f"only), got {adjuster.end!r}", **where)
    low, high = adjuster.range_mm
    if not low < high:
        raise SuspkitInputError(f"range_mm must be [min, max] with min < max, got "
                                f"[{low:g}, {high:g}]", **where)
    return adjuster


def adjuster_tables(adjusters) -> dict[str, dict]:
    """name -> ``[adjusters.NAME]`` table of each adjuster (the file form)."""
    return {a.name: a.to_table() for a in adjusters}


def read_adjusters(corner: Corner) -> tuple[Adjuster, ...]:
    """The corner's adjusters (its file's ``[adjusters.NAME]`` tables,
    checked when it was read)."""
    return tuple(corner.adjusters)


def read_adjuster_tables(corner: Corner, tables: dict) -> tuple[Adjuster, ...]:
    """The ``[adjusters.NAME]`` tables of the corner's file, checked against
    the corner (by :func:`suspkit.hardpoints.corner_from_dict`)."""
    read = Reader(corner.source)
    adjusters = []
    for name, table in tables.items():
        prefix = f"adjusters.{name}"
        table = read.table(tables, name)
        read.keys(table, ADJUSTER_KEYS, prefix, required=("kind", "at"))
        kind = read.choice(table, "kind", KINDS, prefix, what="adjuster kind")
        allowed = places(corner, kind)
        if not allowed:
            read.fail(f"{prefix}.kind", _no_place(corner, kind))
        at = read.choice(table, "at", allowed, prefix, what="place",
                         detail=f" for a {kind} adjuster")
        end = read.choice(table, "end", LINK_ENDS, prefix, default="outer", what="link end")
        direction = (0.0, 1.0, 0.0)
        if "direction" in table:
            d = np.array(read.vector(table["direction"], f"{prefix}.direction"))
            if not np.linalg.norm(d) > 0:
                read.fail(f"{prefix}.direction", "must not be zero")
            direction = tuple(d / np.linalg.norm(d))
        pitch = read.positive(table, "pitch_mm", prefix, required=False)
        limits = DEFAULT_RANGE_MM
        if "range_mm" in table:
            value = table["range_mm"]
            if not isinstance(value, list) or len(value) != 2:
                read.fail(f"{prefix}.range_mm", "must be [min, max] in mm")
            limits = tuple(read.value_number(v, f"{prefix}.range_mm") for v in value)
        adjusters.append(check_adjuster(corner, Adjuster(name, kind, at, direction, pitch,
                                                         limits, end), key=prefix))
    return tuple(adjusters)
