"""The one validation reader: checked access to parsed input files (hardpoint,
vehicle and tire tables) and to option values (manoeuvre inputs).

Every number goes through :func:`check_number`: the right type (``bool`` is not
a number, nor a string, list or table), finite, convertible to a float (a
400-digit integer is an error, not an ``OverflowError``) and inside a stated
range (by default +-:data:`MAX_MAGNITUDE`, so that no product of input numbers
overflows). Keys are checked against the allowed and required sets. Every
problem is one :class:`~suspkit.errors.SuspkitInputError` whose text reads
``FILE: key: problem``.
"""

from __future__ import annotations

import math
import reprlib
from collections.abc import Iterable, Mapping
from typing import NoReturn

from suspkit.errors import SuspkitInputError

# Bound on any number without a tighter range of its own: 1e9^30 is still a finite float.
MAX_MAGNITUDE = 1e9

_REPR = reprlib.Repr()
_REPR.maxlevel = 2
_REPR.maxlist = 4
_REPR.maxdict = 3
_REPR.maxstring = 30
_REPR.maxother = 30


def show(value) -> str:
    """A short, one-line, always-printable representation of an input value."""
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 64:
        return f"a {int(value.bit_length() * math.log10(2)) + 1}-digit integer"
    if isinstance(value, dict):
        return "a table"
    try:
        text = _REPR.repr(value)
    except (RecursionError, ValueError):
        text = f"a {type(value).__name__}"
    return text.replace("\n", " ")


def fail(message: str, *, source: str | None = None, key: str | None = None) -> NoReturn:
    """Raise the one-line input error ``source: key: message``."""
    raise SuspkitInputError(message, source=source, key=key)


def check_number(value, *, source: str | None = None, key: str | None = None,
                 low: float = -MAX_MAGNITUDE, high: float = MAX_MAGNITUDE,
                 positive: bool = False, unit: str = "") -> float:
    """``value`` as a float after every check of the module doc; ``positive``:
    also > 0. The range [low, high] is inclusive and is stated in the message."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        fail(f"must be a number, got {show(value)}", source=source, key=key)
    try:
        number = float(value)
    except OverflowError:
        fail(f"must be a number between {low:g} and {high:g}{unit}, got {show(value)}",
             source=source, key=key)
    if not math.isfinite(number):
        fail(f"must be finite, got {number}", source=source, key=key)
    if positive and number <= 0.0:
        fail(f"must be > 0, got {number:g}", source=source, key=key)
    if not low <= number <= high:
        fail(f"must be between {low:g} and {high:g}{unit}, got {number:g}",
             source=source, key=key)
    return number


def join_key(prefix: str, key: str) -> str:
    """``"front.tire"`` + ``"radius_mm"`` -> ``"front.tire.radius_mm"``."""
    return f"{prefix}.{key}" if prefix else key


class Reader:
    """Typed, validated access to one parsed file; every error names the file
    (``source``) and the dotted key. ``ranges`` maps a key's last component to
    its stated (low, high) range in file units, used unless a call gives one."""

    def __init__(self, source: str, ranges: Mapping[str, tuple[float, float]] | None = None):
        self.source = source
        self.ranges = dict(ranges or {})

    def fail(self, key: str, message: str) -> NoReturn:
        fail(message, source=self.source, key=key)

    def keys(self, table: Mapping, allowed: Iterable[str], prefix: str = "",
             required: Iterable[str] = ()) -> None:
        """Unknown keys and missing required keys are errors."""
        allowed = set(allowed)
        for key in table:
            if key not in allowed:
                self.fail(join_key(prefix, str(key)),
                          f"unknown key (expected one of {', '.join(sorted(allowed))})")
        for key in required:
            if key not in table:
                self.fail(join_key(prefix, key), "missing")

    def table(self, data: Mapping, key: str, prefix: str = "", required: bool = True) -> dict:
        """The sub-table ``data[key]`` ({} when absent and not ``required``)."""
        value = data.get(key)
        full = join_key(prefix, key)
        if value is None:
            if required:
                self.fail(full, f"missing [{full}] table")
            return {}
        if not isinstance(value, dict):
            self.fail(full, f"must be a table, got {show(value)}")
        return value

    def value_number(self, value, key: str, *, positive: bool = False,
                     bounds: tuple[float, float] | None = None) -> float:
        """One number (``key`` the full dotted key) within ``bounds`` or the
        stated range of its last component."""
        low, high = bounds or self.ranges.get(key.rsplit(".", 1)[-1],
                                              (-MAX_MAGNITUDE, MAX_MAGNITUDE))
        return check_number(value, source=self.source, key=key, low=low, high=high,
                            positive=positive)

    def number(self, table: Mapping, key: str, prefix: str = "", required: bool = True,
               default: float | None = None, *, positive: bool = False,
               bounds: tuple[float, float] | None = None) -> float | None:
        """``table[key]`` checked; ``default`` when absent and not ``required``."""
        full = join_key(prefix, key)
        if key not in table:
            if required:
                self.fail(full, "missing")
            return default
        return self.value_number(table[key], full, positive=positive, bounds=bounds)

    def positive(self, table: Mapping, key: str, prefix: str = "", required: bool = True,
                 *, bounds: tuple[float, float] | None = None) -> float | None:
        """A number > 0 (see :meth:`number`)."""
        return self.number(table, key, prefix, required, positive=True, bounds=bounds)

    def fraction(self, table: Mapping, key: str, prefix: str, default: float) -> float:
        """A number between 0 and 1 (``default`` when absent)."""
        return self.number(table, key, prefix, required=False, default=default,
                           bounds=(0.0, 1.0))

    def one_of(self, table: Mapping, keys: tuple[str, str], prefix: str,
               required: bool = True) -> tuple[str | None, float | None]:
        """(key, positive value) of the one of ``keys`` the table gives;
        (None, None) when it gives neither and neither is ``required``."""
        given = [k for k in keys if k in table]
        if len(given) > 1 or (required and not given):
            what = "give only one of" if given else "missing: give one of"
            self.fail(join_key(prefix, keys[0]), f"{what} {' / '.join(keys)}")
        if not given:
            return None, None
        return given[0], self.positive(table, given[0], prefix)

    def string(self, table: Mapping, key: str, prefix: str = "",
               default: str | None = None) -> str | None:
        """A string (``default`` when absent)."""
        if key not in table:
            return default
        value = table[key]
        if not isinstance(value, str):
            self.fail(join_key(prefix, key), f"must be a string, got {show(value)}")
        return value

    def boolean(self, table: Mapping, key: str, prefix: str = "", default: bool = False) -> bool:
        """``true`` or ``false`` (``default`` when absent)."""
        value = table.get(key, default)
        if not isinstance(value, bool):
            self.fail(join_key(prefix, key), f"must be true or false, got {show(value)}")
        return value

    def choice(self, table: Mapping, key: str, choices: Iterable[str], prefix: str = "",
               default: str | None = None, what: str = "value", detail: str = "") -> str:
        """One of ``choices`` (a string); missing without a ``default`` is an error.
        The message reads ``unknown WHAT 'value'DETAIL (one of ...)``."""
        choices = tuple(choices)
        full = join_key(prefix, key)
        if key not in table:
            if default is None:
                self.fail(full, f"missing (one of {', '.join(choices)})")
            return default
        value = table[key]
        if not isinstance(value, str) or value not in choices:
            self.fail(full, f"unknown {what} {show(value)}{detail} (one of {', '.join(choices)})")
        return value

    def vector(self, value, key: str, scale: float = 1.0, *,
               bounds: tuple[float, float] | None = None, unit: str = "") -> list[float]:
        """``[x, y, z]``: three numbers, each checked, times ``scale``. ``bounds``
        (after scaling) are checked on the values as given, stated in ``unit``."""
        if not isinstance(value, list) or len(value) != 3:
            self.fail(key, f"must be [x, y, z], got {show(value)}")
        low, high = bounds or (-MAX_MAGNITUDE * scale, MAX_MAGNITUDE * scale)
        return [check_number(v, source=self.source, key=key, low=low / scale, high=high / scale,
                             unit=unit) * scale for v in value]
