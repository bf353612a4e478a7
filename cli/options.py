"""Option parsing shared by the commands: ranges, numbers and step counts read
from option text, so that every mistake is one line on stderr and exit 2
(a :class:`~suspkit.errors.SuspkitInputError` naming the option)."""

from __future__ import annotations

import math

from suspkit.errors import SuspkitInputError

DEFAULT_BUMP = "-50:50"   # mm, spec section 4
DEFAULT_STEPS = 51
MAX_STEPS = 10_001


#: Largest |MIN| / |MAX| of a range option per unit: 100 m of travel or rack (far
#: beyond any linkage, which locks up first and says where), body roll to +-90 deg.
RANGE_LIMIT = {"mm": 1e5, "deg": 90.0}


def parse_range(text: str, option: str, unit: str) -> tuple[float, float]:
    """``"MIN:MAX"`` -> (min, max), finite, within :data:`RANGE_LIMIT`, min < max."""
    parts = text.split(":")
    if len(parts) != 2:
        raise SuspkitInputError(f"expected MIN:MAX in {unit}, got {text!r}", key=option)
    try:
        low, high = (float(p) for p in parts)
    except ValueError:
        raise SuspkitInputError(f"expected MIN:MAX in {unit} (two numbers), got {text!r}",
                                key=option) from None
    if not (math.isfinite(low) and math.isfinite(high)):
        raise SuspkitInputError(f"MIN and MAX must be finite, got {text!r}", key=option)
    limit = RANGE_LIMIT[unit]
    if max(abs(low), abs(high)) > limit:
        raise SuspkitInputError(f"MIN and MAX must be within +-{limit:g} {unit}, got {text!r}",
                                key=option)
    if low >= high:
        raise SuspkitInputError(f"MIN must be less than MAX, got {text!r}", key=option)
    return low, high


def parse_number(text: str, option: str, unit: str, *, positive: bool = False) -> float:
    """A finite number (``positive``: > 0) within :data:`RANGE_LIMIT` from an
    option's text."""
    try:
        value = float(text)
    except ValueError:
        raise SuspkitInputError(f"expected a number in {unit}, got {text!r}",
                                key=option) from None
    if not math.isfinite(value) or (positive and value <= 0.0):
        need = "a positive" if positive else "a finite"
        raise SuspkitInputError(f"expected {need} number in {unit}, got {text!r}", key=option)
    limit = RANGE_LIMIT.get(unit, math.inf)
    if abs(value) > limit:
        raise SuspkitInputError(f"must be within +-{limit:g} {unit}, got {text!r}", key=option)
    return value


def parse_steps(text: str) -> int:
    """Number of states per sweep (per axis for a grid): an integer 2..MAX_STEPS."""
    try:
        steps = int(text)
    except ValueError:
        raise SuspkitInputError(f"expected a whole number of states, got {text!r}",
                                key="--steps") from None
    if not 2 <= steps <= MAX_STEPS:
        raise SuspkitInputError(f"must be between 2 and {MAX_STEPS}, got {steps}", key="--steps")
    return steps
