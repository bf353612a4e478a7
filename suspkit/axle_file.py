"""Axle files: one TOML file describes a whole dependent axle (both sides).

Frame ISO 8855 (x forward, y left, z up), origin on the ground under the axle
centerline at design ride height; every length held by an :class:`AxleFile`
is in mm whatever the file's ``units``. Schema: docs/axles.md.

A file is marked ``kind = "axle"`` at the top and keeps its points in the
tables ``[left]`` (mirrored y -> -y to the right side unless ``[right]`` gives
a point again), ``[right]`` (only the right points that differ from the
mirror) and ``[center]`` (points not mirrored: the upper link of a 3-link, the
Panhard rod, the Watt linkage, the A-arm apex, the twist beam's shear center).
It has no ``[points]`` table, so the corner-file readers and the corner
discovery of the tests never take it for a corner.

What each ``type`` needs is data (:data:`AXLE_TYPES`): the side and center
points, and the two-force links as (link, chassis point, axle point). Every
problem is one :class:`~suspkit.errors.SuspkitInputError` ``FILE: key: problem``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

import numpy as np

from suspkit.hardpoints import UNIT_TO_MM, _point, read_toml
from suspkit.validation import Reader

MIN_LENGTH_MM = 1.0          # shortest link / pivot axis accepted
SIDES = ("left", "right")


@dataclass(frozen=True)
class AxleType:
    """What one dependent-axle type needs. ``side_links`` / ``center_links``:
    link names; a link ``name`` has the points ``name_body`` (chassis) and
    ``name_axle`` (on the axle), per side (``[left]``) or once (``[center]``).
    ``side_points`` / ``center_points``: further required points;
    ``spring_seats``: each side needs ``spring_body`` / ``spring_axle`` (not a
    leaf spring, whose leaf is the spring). ``about``: one line for the docs."""

    about: str
    side_links: tuple[str, ...] = ()
    center_links: tuple[str, ...] = ()
    side_points: tuple[str, ...] = ()
    center_points: tuple[str, ...] = ()
    spring_seats: bool = True


_SOLID = ("lower_link",)
AXLE_TYPES = MappingProxyType({
    "panhard_3link": AxleType("solid axle: two lower trailing links, one upper link, a Panhard rod",
                              _SOLID, ("upper_link", "panhard_rod")),
    "watt_3link": AxleType("solid axle: two lower trailing links, one upper link, a Watt linkage",
                           _SOLID, ("upper_link",),
                           center_points=("watt_pivot", "watt_upper", "watt_lower",
                                          "watt_upper_end", "watt_lower_end")),
    "triangulated_4link": AxleType("solid axle: two lower trailing links, two upper links "
                                   "converging on the axle", _SOLID + ("upper_link",)),
    "parallel_4link": AxleType("solid axle: two lower and two upper trailing links, a Panhard rod",
                               _SOLID + ("upper_link",), ("panhard_rod",)),
    "a_arm": AxleType("solid axle: two lower trailing links, an A-arm with its apex on the axle",
                      _SOLID, side_points=("a_arm_body",), center_points=("a_arm_apex",)),
    "de_dion": AxleType("De Dion tube (differential on the body) guided as a Panhard 3-link",
                        _SOLID, ("upper_link", "panhard_rod")),
    "leaf_spring": AxleType("solid axle on two leaf springs (SAE 3-link: front eye, axle seat, "
                            "shackle)",
                            side_points=("front_eye", "axle_seat", "rear_eye", "shackle_body"),
                            spring_seats=False),
    "twist_beam": AxleType("twist beam: two trailing arms joined by a cross beam",
                           side_points=("arm_pivot",), center_points=("shear_center",)),
})
SPRING_POINTS = ("spring_body", "spring_axle")
OPTIONAL_SIDE_POINTS = ("damper_body", "damper_axle")
TOP_KEYS = ("kind", "type", "name", "units", "source", "wheel", "left", "right", "center",
            "watt", "bushings")
WHEEL_KEYS = ("center", "radius", "width", "static_camber_deg", "static_toe_deg")
BUSHING_KEYS = ("radial_N_per_mm", "axial_N_per_mm")


@dataclass(frozen=True)
class AxleLink:
    """A two-force link: ``body_point`` on the chassis, ``axle_point`` on the
    axle (point names of :attr:`AxleFile.points_mm`); ``bushing``: the
    (radial, axial) rates of its end bushings in N/mm, None for ball joints."""

    name: str
    body_point: str
    axle_point: str
    bushing_N_per_mm: tuple[float, float] | None = None


@dataclass(frozen=True)
class AxleFile:
    """A validated axle file. ``points_mm``: every point (mm, vehicle frame),
    side points named ``<point>_left`` / ``<point>_right``, center points by
    their own name; ``links``: the type's two-force links; ``watt_pivot_on``:
    ``"axle"`` or ``"body"`` (watt_3link only, else None). Wheel centers and
    the track (mm, = y_left - y_right of the wheel centers)."""

    source: str
    name: str
    type: str
    points_mm: MappingProxyType
    links: tuple[AxleLink, ...]
    wheel_center_left_mm: np.ndarray
    wheel_center_right_mm: np.ndarray
    wheel_radius_mm: float
    wheel_width_mm: float
    static_camber_deg: float
    static_toe_deg: float
    watt_pivot_on: str | None = None

    @property
    def track_mm(self) -> float:
        return float(self.wheel_center_left_mm[1] - self.wheel_center_right_mm[1])

    def side_point(self, name: str, side: str) -> np.ndarray:
        """The point ``name`` of ``side`` (``"left"`` / ``"right"``), mm."""
        return self.points_mm[f"{name}_{side}"]


def is_axle_file(data: dict) -> bool:
    """Whether a parsed TOML table is an axle file (``kind = "axle"``)."""
    return data.get("kind") == "axle"


def load_axle(path: str | Path) -> AxleFile:
    """Read and validate an axle file (TOML; docs/axles.md)."""
    path = Path(path)
    return axle_from_dict(read_toml(path), source=str(path))


def _side_points(axle_type: AxleType) -> tuple[str, ...]:
    names = [f"{link}_{end}" for link in axle_type.side_links for end in ("body", "axle")]
    return tuple(names) + axle_type.side_points + (SPRING_POINTS if axle_type.spring_seats
                                                   else ())


def _center_points(axle_type: AxleType) -> tuple[str, ...]:
    names = [f"{link}_{end}" for link in axle_type.center_links for end in ("body", "axle")]
    return tuple(names) + axle_type.center_points


def axle_from_dict(data: dict, *, source: str = "<dict>") -> AxleFile:
    """Validate a parsed axle table and build an :class:`AxleFile` (mm)."""
    read = Reader(source)
    read.keys(data, TOP_KEYS, required=("kind", "type", "wheel", "left"))
    if data["kind"] != "axle":
        read.fail("kind", f"must be \"axle\" in an axle file, got {data['kind']!r}")
    kind = read.choice(data, "type", AXLE_TYPES, what="axle type")
    axle_type = AXLE_TYPES[kind]
    units = read.choice(data, "units", UNIT_TO_MM, default="mm", what="units")
    scale = UNIT_TO_MM[units]
    name = read.string(data, "name", default=Path(source).stem)
    read.string(data, "source")

    wheel = read.table(data, "wheel")
    read.keys(wheel, WHEEL_KEYS, "wheel", required=("center", "radius"))
    radius = read.positive(wheel, "radius", "wheel", bounds=(100.0 / scale, 800.0 / scale)) * scale
    width = (read.positive(wheel, "width", "wheel", required=False) or 150.0 / scale) * scale
    camber, toe = (read.number(wheel, k, "wheel", required=False, default=0.0,
                               bounds=(-20.0, 20.0))
                   for k in ("static_camber_deg", "static_toe_deg"))
    wc = _point(read, wheel["center"], units, "wheel.center")
    if wc[1] <= 0.0:
        read.fail("wheel.center", "y must be > 0: the left wheel center (ISO y left; the right "
                  "one is its mirror)")

    side_names = _side_points(axle_type)
    side_all = side_names + OPTIONAL_SIDE_POINTS + (() if axle_type.spring_seats
                                                    else SPRING_POINTS)
    points: dict[str, np.ndarray] = {}
    left = read.table(data, "left")
    right = read.table(data, "right", required=False)
    read.keys(left, side_all, "left", required=side_names)
    read.keys(right, side_all, "right")
    for key in side_all:
        if key not in left:
            if key in right:
                read.fail(f"right.{key}", "given on the right only: give it in [left]")
            continue
        p = _point(read, left[key], units, f"left.{key}")
        points[f"{key}_left"] = p
        points[f"{key}_right"] = (_point(read, right[key], units, f"right.{key}")
                                  if key in right else p * np.array([1.0, -1.0, 1.0]))
    center_names = _center_points(axle_type)
    center = read.table(data, "center", required=bool(center_names))
    read.keys(center, center_names, "center", required=center_names)
    for key in center_names:
        points[key] = _point(read, center[key], units, f"center.{key}")

    watt_on = None
    watt = read.table(data, "watt", required=False)
    if kind == "watt_3link":
        read.keys(watt, ("pivot_on",), "watt")
        watt_on = read.choice(watt, "pivot_on", ("axle", "body"), "watt", default="axle",
                              what="Watt center pivot body")
    elif watt:
        read.fail("watt", f"only a watt_3link has a [watt] table (type is {kind!r})")

    bushings = read.table(data, "bushings", required=False)
    link_names = [f"{link}_{side}" for link in axle_type.side_links for side in SIDES]
    link_names += list(axle_type.center_links)
    read.keys(bushings, axle_type.side_links + axle_type.center_links, "bushings")
    links = []
    for link in link_names:
        base = link.rsplit("_", 1)[0] if link.endswith(SIDES) else link
        suffix = link[len(base):]
        rates = None
        if base in bushings:
            table = read.table(bushings, base, "bushings")
            read.keys(table, BUSHING_KEYS, f"bushings.{base}", required=BUSHING_KEYS)
            rates = tuple(read.positive(table, k, f"bushings.{base}") for k in BUSHING_KEYS)
        links.append(AxleLink(link, f"{base}_body{suffix}", f"{base}_axle{suffix}", rates))
    for link in links:
        length = np.linalg.norm(points[link.body_point] - points[link.axle_point])
        if length < MIN_LENGTH_MM:
            base = link.body_point.removesuffix("_left").removesuffix("_right")
            table = "center" if link.name in axle_type.center_links else link.name.rsplit("_")[-1]
            read.fail(f"{table}.{base}", f"the {link.name} has zero length "
                      f"({length:.3g} mm < {MIN_LENGTH_MM:g} mm)")
    return AxleFile(source=source, name=name, type=kind, points_mm=MappingProxyType(points),
                    links=tuple(links), wheel_center_left_mm=wc,
                    wheel_center_right_mm=wc * np.array([1.0, -1.0, 1.0]),
                    wheel_radius_mm=radius, wheel_width_mm=width, static_camber_deg=camber,
                    static_toe_deg=toe, watt_pivot_on=watt_on)
