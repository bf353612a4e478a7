"""The shipped corner files, for the tests that run over every one: any TOML in
hardpoints/ with a ``type`` and a ``[points]`` table (vehicle files have no
[points]; axle files live in hardpoints/axles/), so a new example joins every
such test by being there."""

from pathlib import Path

import numpy as np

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


AXLES = HARDPOINTS / "axles"


def axle_files() -> list[Path]:
    """Every axle file shipped in hardpoints/axles/ (``kind = "axle"``), sorted."""
    return [p for p in sorted(AXLES.glob("*.toml")) if read_toml(p).get("kind") == "axle"]


def axle_data(stem: str) -> dict:
    """The parsed table of the shipped axle file ``stem`` (a fresh copy to edit)."""
    return read_toml(AXLES / f"{stem}.toml")


def a_arm_axle() -> dict:
    """The pickup's lower links with an A-arm above the axle, its apex on the
    axle's center plane."""
    raw = axle_data("pickup_rear_4link")
    raw["type"] = "a_arm"
    del raw["left"]["upper_link_body"], raw["left"]["upper_link_axle"]
    raw["left"]["a_arm_body"] = [480.0, 420.0, 560.0]
    raw["center"] = {"a_arm_apex": [-30.0, 0.0, 540.0]}
    return raw


def parallel_4link_axle() -> dict:
    """The pickup with parallel upper links and a Panhard rod."""
    raw = axle_data("pickup_rear_4link")
    raw["type"] = "parallel_4link"
    raw["left"]["upper_link_body"] = [560.0, 520.0, 560.0]
    raw["left"]["upper_link_axle"] = [-40.0, 520.0, 520.0]
    raw["center"] = {"panhard_rod_body": [-120.0, -600.0, 430.0],
                     "panhard_rod_axle": [-120.0, 600.0, 430.0]}
    return raw


def axle_variants() -> dict[str, dict]:
    """Axle tables of the types no shipped file has (an A-arm, a parallel 4-link,
    a De Dion tube, the Watt pivot on the body), built from shipped files."""
    de_dion = axle_data("heavy_truck_rear_panhard")
    de_dion["type"] = "de_dion"
    watt_body = axle_data("watt_sedan_rear")
    watt_body["watt"]["pivot_on"] = "body"
    return {"a_arm": a_arm_axle(), "parallel_4link": parallel_4link_axle(), "de_dion": de_dion,
            "watt_pivot_on_body": watt_body}


def _rod_along_the_links() -> dict:
    raw = axle_data("heavy_truck_rear_panhard")
    raw["center"]["panhard_rod_body"] = [750.0, 600.0, 520.0]     # along x: no lateral hold
    return raw


def _parallel_triangulated_links() -> dict:
    raw = axle_data("pickup_rear_4link")
    raw["left"]["lower_link_body"] = [600.0, 520.0, 330.0]
    raw["left"]["upper_link_axle"] = [-40.0, 500.0, 520.0]
    return raw


def _vertical_lower_links() -> dict:
    raw = axle_data("heavy_truck_rear_panhard")
    raw["left"]["lower_link_body"] = [0.0, 600.0, 900.0]
    return raw


def _upper_link_on_a_lower_link_line() -> dict:
    raw = axle_data("heavy_truck_rear_panhard")
    body, end = (np.array(raw["left"][k]) for k in ("lower_link_body", "lower_link_axle"))
    raw["center"]["upper_link_axle"] = list(end + 0.25 * (body - end))
    raw["center"]["upper_link_body"] = list(end + 0.75 * (body - end))
    return raw


BAD_AXLES = {
    "rod_along_the_links": (_rod_along_the_links, "the axle is free to move laterally"),
    "parallel_triangulated_links": (_parallel_triangulated_links,
                                    "the axle is free to move laterally"),
    "vertical_lower_links": (_vertical_lower_links, "the axle is free to"),
    "upper_link_on_a_lower_link_line": (_upper_link_on_a_lower_link_line,
                                        "the links lock the axle twice: the upper_link repeats"),
}
"""Axle tables whose links leave the axle free or lock it, and the words each
solver's load-time check must say (the reference's and the main path's)."""


def load_error(check, raw: dict, source: str = "axle.toml") -> str:
    """The one-line error ``check(axle)`` raises for the axle table ``raw``
    (a solver's load-time check), checked to name the file first."""
    import pytest

    from suspkit.axle_file import axle_from_dict
    from suspkit.errors import SuspkitInputError

    with pytest.raises(SuspkitInputError) as err:
        check(axle_from_dict(raw, source=source))
    text = str(err.value)
    assert "\n" not in text and text.startswith(f"{source}: ")
    return text
