"""The shipped corner files, for the tests that run over every one: any TOML in
hardpoints/ with a ``type`` and a ``[points]`` table (vehicle files have no
[points]; axle files live in hardpoints/axles/), so a new example joins every
such test by being there."""

from pathlib import Path

from suspkit.hardpoints import read_toml

HARDPOINTS = Path(__file__).resolve().parent.parent / "hardpoints"


def corner_files() -> list[Path]:
    """Every corner file shipped in hardpoints/, sorted."""
    found = []
    for path in sorted(HARDPOINTS.glob("*.toml")):
        data = read_toml(path)
        if "type" in data and isinstance(data.get("points"), dict):
            found.append(path)
    return found
