"""The one exception type for mistakes a user can make (bad files, bad options,
infeasible targets, a linkage that locks up inside the requested travel).

The CLI turns it into one line on stderr and exit code 2.
"""


class SuspkitInputError(Exception):
    """A user-caused problem; ``str(err)`` is a one-line message naming the
    file, the key and what is wrong."""

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None):
        self.source = source
        self.key = key
        self.message = message
        parts = [p for p in (source, key) if p]
        super().__init__(one_line(": ".join([*parts, message])))


# Characters str.splitlines() breaks at: echoed from user input, they are escaped.
_LINE_BREAKS = {c: repr(c)[1:-1] for c in "\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029"}


def one_line(text: str) -> str:
    """``text`` with every line-breaking character written as its escape."""
    return text.translate(str.maketrans(_LINE_BREAKS))


class LinkageLockupError(SuspkitInputError):
    """The linkage cannot reach a requested state (does not converge, singular
    Jacobian, a link fully stretched or a rocker past center). ``travel_mm`` /
    ``rack_mm`` name where it happened."""

    def __init__(self, message: str, *, source: str | None = None,
                 travel_mm: float | None = None, rack_mm: float | None = None):
        self.travel_mm = travel_mm
        self.rack_mm = rack_mm
        super().__init__(message, source=source)
