"""Hardpoint files: TOML schema, units, validation and left/right mirroring.

Frame ISO 8855 (x forward, y left, z up), origin on the ground under the axle
centerline at design ride height. A file describes the LEFT corner (y > 0);
:meth:`Corner.mirrored` gives the right one (y -> -y). Every length held by a
:class:`Corner` is in mm whatever the file's ``units``.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from suspkit.adjusters import Adjuster, adjuster_tables, read_adjuster_tables
from suspkit.compliances import Compliances, read_compliances
from suspkit.errors import SuspkitInputError
from suspkit.files import read_text, write_output_file
from suspkit.plausibility import check_corner
from suspkit.suspension_types import (
    ATTACH_KEYS,
    ATTACH_PREFIX,
    COMMON_OPTIONAL_POINTS,
    RACK_POINTS,
    SUSPENSION_TYPES,
    SuspensionType,
)
from suspkit.toml_writer import format_hardpoint_toml
from suspkit.validation import Reader

UNIT_TO_MM = {"mm": 1.0, "m": 1000.0, "in": 25.4}

# The per-type schema, read from the one description of each type.
REQUIRED_POINTS = {name: t.required_points for name, t in SUSPENSION_TYPES.items()}
OPTIONAL_POINTS = COMMON_OPTIONAL_POINTS
BODIES = {name: t.attach_bodies for name, t in SUSPENSION_TYPES.items()}
DEFAULT_ATTACH = {name: dict(t.default_attach) for name, t in SUSPENSION_TYPES.items()}

MIN_LENGTH_MM = 0.01
MAX_COORDINATE_MM = 1e5        # |coordinate| limit of the number check (100 m)
MAX_WIDTH_MM = 2000.0
TOP_KEYS = ("name", "type", "units", "steered", "wheel", "points", "attach", "notes",
            "bushings", "adjusters")
WHEEL_KEYS = ("center", "radius", "width", "static_camber_deg", "static_toe_deg")
PLAUSIBLE_RADIUS_MM = (50.0, 1000.0)   # loaded radius of any road wheel, kart to truck


def design_spin_axis(static_camber_deg: float, static_toe_deg: float, y_sign: float
                     ) -> np.ndarray:
    """Unit outboard spin axis (ISO frame) of a wheel with the given static
    camber and toe (deg) on the side ``y_sign`` (+1 left, -1 right): negative
    camber tips the outboard end of the axle up; toe-in turns it forward (left
    wheel) so the front of the wheel points inboard."""
    gamma = math.radians(static_camber_deg)
    delta = math.radians(static_toe_deg)
    axis = np.array([math.sin(delta) * math.cos(gamma),
                     math.cos(delta) * math.cos(gamma),
                     -math.sin(gamma)])
    axis[1] *= y_sign
    return axis


@dataclass(frozen=True)
class Corner:
    """One suspension corner in the ISO vehicle frame, lengths in mm.

    ``points`` maps hardpoint names (spec section 2) to (3,) arrays; optional
    damper points are filled from the spring's when absent. ``attach`` maps each
    moving link end to the body it is on. ``side`` is "left" or "right".
    ``compliances``: the ``[bushings]`` table (:mod:`suspkit.compliances`;
    None = none given, rigid); ``adjusters``: the ``[adjusters.NAME]``
    tables (:mod:`suspkit.adjusters`), checked against the corner.
    """

    name: str
    type: str
    source: str
    steered: bool
    wheel_center_mm: np.ndarray
    wheel_radius_mm: float
    wheel_width_mm: float
    static_camber_deg: float
    static_toe_deg: float
    points: dict[str, np.ndarray]
    attach: dict[str, str]
    side: str = "left"
    compliances: Compliances | None = None
    adjusters: tuple[Adjuster, ...] = ()

    @property
    def extra(self) -> dict:
        """The typed ``compliances`` and ``adjusters`` as the mapping older
        callers read (``"compliances"`` only when the file has
        ``[bushings]``; ``"adjusters"`` as their file tables)."""
        out: dict = {"adjusters": adjuster_tables(self.adjusters)}
        if self.compliances is not None:
            out["compliances"] = self.compliances
        return out

    @property
    def has_arb(self) -> bool:
        return "arb_link_outer" in self.points

    @property
    def kind(self) -> SuspensionType:
        """The description of this corner's suspension type."""
        return SUSPENSION_TYPES[self.type]

    @property
    def has_rocker(self) -> bool:
        return self.kind.rocker

    @property
    def has_upper_arm(self) -> bool:
        return self.kind.has_upper_arm

    @property
    def y_sign(self) -> float:
        """+1 for the left corner, -1 for the right: multiplies y to get 'outboard'."""
        return 1.0 if self.side == "left" else -1.0

    def spin_axis_design(self) -> np.ndarray:
        """Unit outboard spin axis at design from static camber and toe.

        Negative camber tips the outboard end of the axle up; toe-in turns it
        forward (left corner) so the front of the wheel points inboard.
        """
        return design_spin_axis(self.static_camber_deg, self.static_toe_deg, self.y_sign)

    def mirrored(self) -> Corner:
        """The corner on the other side of the vehicle (y -> -y)."""
        flip = np.array([1.0, -1.0, 1.0])
        return replace(
            self,
            side="right" if self.side == "left" else "left",
            wheel_center_mm=self.wheel_center_mm * flip,
            points={k: v * flip for k, v in self.points.items()},
        )

    def with_points(self, **points_mm) -> Corner:
        """A copy with some hardpoints moved (mm, this corner's side), re-validated."""
        merged = dict(self.points)
        for key, value in points_mm.items():
            if key not in merged:
                raise SuspkitInputError(f"unknown point for a {self.type} corner",
                                        source=self.source, key=f"points.{key}")
            merged[key] = np.asarray(value, dtype=float)
        corner = replace(self, points=merged)
        _check_geometry(corner)
        return corner


def corner_to_dict(corner: Corner) -> dict:
    """The hardpoint-file table of a corner (mm); a right corner is written as
    its left mirror, since files describe the left corner."""
    left = corner if corner.side == "left" else corner.mirrored()

    def xyz(v) -> list[float]:
        return [round(float(c), 6) + 0.0 for c in v]   # + 0.0: no "-0.0"

    return {
        "name": left.name,
        "type": left.type,
        "units": "mm",
        "steered": left.steered,
        "wheel": {"center": xyz(left.wheel_center_mm), "radius": float(left.wheel_radius_mm),
                  "width": float(left.wheel_width_mm),
                  "static_camber_deg": float(left.static_camber_deg),
                  "static_toe_deg": float(left.static_toe_deg)},
        "points": {name: xyz(p) for name, p in left.points.items()},
        "attach": dict(left.attach),
    }


def write_corner(corner: Corner, path: str | Path, *, option: str = "--out",
                 force: bool = False, inputs: tuple[Path, ...] = ()) -> Path:
    """Write ``corner`` to a hardpoint TOML file, atomically and under the
    overwrite policy (:func:`suspkit.files.write_output_file`: never over an
    input file or a file suspkit did not write, unless ``force``); problems
    become input errors."""
    return write_output_file(Path(path), format_hardpoint_toml(corner_to_dict(corner)),
                             option=option, force=force, inputs=inputs)


def load_corner(path: str | Path) -> Corner:
    """Read and validate a left-corner hardpoint file (TOML, spec section 2)."""
    path = Path(path)
    data = read_toml(path)
    return corner_from_dict(data, source=str(path))


def named_file(reader: Reader, table: dict, key: str, prefix: str, base_dir: Path | None,
               what: str) -> tuple[Path, dict] | None:
    """The file ``table[key]`` names (``prefix.key`` in messages; relative to
    ``base_dir``, the naming file's folder) and its parsed TOML; None when the key is
    absent; a one-line error when it cannot be read (``what``: "corner file" ...)."""
    ref = reader.string(table, key, prefix)
    if ref is None:
        return None
    path = Path(ref)
    if not path.is_absolute() and base_dir is not None:
        path = base_dir / path
    shown = str(path) if len(str(path)) <= 200 else f"{str(path)[:200]}..."
    try:
        found = path.is_file()
    except (OSError, ValueError) as err:        # a name too long, a NUL byte
        reader.fail(f"{prefix}.{key}", f"{what} {shown} cannot be read "
                    f"({getattr(err, 'strerror', None) or err})")
    if not found:
        reader.fail(f"{prefix}.{key}", f"{what} {shown} not found")
    return path, read_toml(path)


def read_toml(path: Path) -> dict:
    """Parse a TOML file, turning I/O and syntax errors into one-line input errors."""
    text = read_text(path, expected="a TOML file")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SuspkitInputError(_toml_error_message(text, err), source=str(path)) from None
    except RecursionError:
        raise SuspkitInputError("not valid input: arrays or tables nested too deep",
                                source=str(path)) from None
    except ValueError as err:        # an integer beyond Python's 4300-digit conversion limit
        raise SuspkitInputError(f"not valid input: {str(err).split(':')[0]}",
                                source=str(path)) from None


def _toml_error_message(text: str, err: tomllib.TOMLDecodeError) -> str:
    """tomllib's message with the key of the offending line named."""
    match = re.search(r"at line (\d+)", str(err))
    if match:
        lines = text.splitlines()
        number = int(match.group(1))
        text = lines[number - 1].strip() if 0 < number <= len(lines) else ""
        key = text.split("=", 1)[0].strip() if "=" in text else text
        if "overwrite" in str(err) or "twice" in str(err):
            return f"line {number}: duplicate key {key!r} ({err})"
        if key:
            return f"line {number}: not valid TOML near {key!r} ({err})"
    return f"not valid TOML ({err})"


def corner_from_dict(data: dict, *, source: str = "<dict>") -> Corner:
    """Validate a parsed hardpoint table and build a :class:`Corner` (mm, left side)."""
    read = Reader(source)
    read.keys(data, TOP_KEYS)
    kind = read.choice(data, "type", SUSPENSION_TYPES, what="suspension type")
    units = read.choice(data, "units", UNIT_TO_MM, default="mm", what="units")
    scale = UNIT_TO_MM[units]
    steered = read.boolean(data, "steered", default=True)

    wheel = read.table(data, "wheel")
    read.keys(wheel, WHEEL_KEYS, "wheel", required=("center", "radius"))
    radius = read.positive(wheel, "radius", "wheel") * scale
    if not PLAUSIBLE_RADIUS_MM[0] <= radius <= PLAUSIBLE_RADIUS_MM[1]:
        low, high = PLAUSIBLE_RADIUS_MM
        read.fail("wheel.radius", f"{radius:g} mm is not a plausible wheel radius "
                  f"({low:g}..{high:g} mm): check units = {units!r}")
    center = _point(read, wheel["center"], units, "wheel.center")
    if center[1] <= 0.0:
        read.fail("wheel.center",
                  "y must be > 0: a corner file describes the LEFT corner (ISO y left)")
    width = read.positive(wheel, "width", "wheel", required=False)
    width = 150.0 if width is None else width * scale
    if width > MAX_WIDTH_MM:
        read.fail("wheel.width", f"{width:g} mm is wider than {MAX_WIDTH_MM:g} mm: "
                  f"check units = {units!r}")
    angles = {key: read.number(wheel, key, "wheel", required=False, default=0.0)
              for key in ("static_camber_deg", "static_toe_deg")}
    for key, value in angles.items():
        if abs(value) > 20.0:
            read.fail(f"wheel.{key}", f"{value} deg is outside +-20 deg (degrees expected)")

    raw_points = read.table(data, "points")
    required = REQUIRED_POINTS[kind]
    optional = SUSPENSION_TYPES[kind].optional_points
    for key in raw_points:
        if key not in required and key not in optional:
            read.fail(f"points.{key}", f"unknown point for a {kind} corner "
                      f"(expected {', '.join(required + optional)})")
    for key in required:
        if key not in raw_points:
            read.fail(f"points.{key}", f"missing point (required for a {kind} corner)")
    points = {k: _point(read, v, units, f"points.{k}") for k, v in raw_points.items()}
    template = SUSPENSION_TYPES[kind]
    for group, what in template.groups:
        given = [k for k in group if k in points]
        if given and len(given) != len(group):
            missing = [k for k in group if k not in points]
            read.fail(f"points.{missing[0]}", f"missing point ({what})")
    for point, source_point in SUSPENSION_TYPES[kind].point_defaults:
        points.setdefault(point, points[source_point].copy())

    raw_attach = read.table(data, "attach", required=False)
    read.keys(raw_attach, ATTACH_KEYS, "attach")
    attach = dict(DEFAULT_ATTACH[kind])
    for key in raw_attach:
        attach[key] = read.choice(raw_attach, key, BODIES[kind], "attach", what="body",
                                  detail=f" for a {kind} corner")
    for key, body in attach.items():      # a default "attach:<end>" follows that end
        if body.startswith(ATTACH_PREFIX):
            attach[key] = attach[body[len(ATTACH_PREFIX):]]
    attach.setdefault("damper_outer", attach["spring_outer"])
    if steered and not all(k in points for k in RACK_POINTS):
        read.fail("steered", f"a steered {kind} corner needs its steering link "
                  f"({', '.join(RACK_POINTS)} ...): give it, or steered = false")
    built = template.built_bodies(points, steered)
    carried = {end for end, _ in template.carried}
    for key in list(attach):
        if key not in points or key not in carried:
            attach.pop(key)       # an end this corner does not have (no bar, no rod)
        elif attach[key] not in built:
            read.fail(f"attach.{key}", f"{attach[key]!r} is not a body of this {kind} corner "
                      f"(its bodies: {', '.join(b for b in BODIES[kind] if b in built)})")
    for link in template.links:       # a link jointed to the body it closes on is no link
        end = link.parent[len(ATTACH_PREFIX):]
        if link.parent.startswith(ATTACH_PREFIX) and attach.get(end) == link.closes_on:
            others = [b for b in BODIES[kind] if b != link.closes_on and b in built]
            read.fail(f"attach.{end}", f"the {link.body}'s outer end must be on "
                      f"{', '.join(others[:-1])} or {others[-1]}")

    read.string(data, "notes")
    compliances = None
    if "bushings" in data:
        compliances = read_compliances(read, read.table(data, "bushings"), points,
                                       steered=steered, has_rocker=template.rocker,
                                       chassis_points=template.chassis_points)
    corner = Corner(
        name=read.string(data, "name", default=Path(source).stem), type=kind, source=source,
        steered=steered, wheel_center_mm=center, wheel_radius_mm=radius, wheel_width_mm=width,
        static_camber_deg=angles["static_camber_deg"], static_toe_deg=angles["static_toe_deg"],
        points=points, attach=attach, compliances=compliances,
    )
    _check_geometry(corner)
    tables = read.table(data, "adjusters", required=False)
    if tables:        # an unknown kind or place is an error at load
        corner = replace(corner, adjusters=read_adjuster_tables(corner, tables))
    return corner


def _point(read: Reader, value, units: str, key: str) -> np.ndarray:
    """A checked [x, y, z] in mm, each coordinate within +-MAX_COORDINATE_MM."""
    return np.array(read.vector(value, key, UNIT_TO_MM[units], unit=f" {units}",
                                bounds=(-MAX_COORDINATE_MM, MAX_COORDINATE_MM)))


def _check_geometry(corner: Corner) -> None:
    """Coincident points, zero-length links, arms with no lever, and what cannot
    be a corner (:func:`suspkit.plausibility.check_corner`)."""
    check_corner(corner)
    pts = corner.points
    kind = corner.kind
    for a, b, what in kind.distinct:
        if a in pts and b in pts and np.linalg.norm(pts[a] - pts[b]) < MIN_LENGTH_MM:
            raise SuspkitInputError(
                f"coincides with {b}: the {what} has zero length",
                source=corner.source, key=f"points.{a}")
    for p, a, b, what in kind.off_axis:
        if p in pts and a in pts and b in pts:
            axis = pts[b] - pts[a]
            arm = np.linalg.norm(np.cross(pts[p] - pts[a], axis)) / np.linalg.norm(axis)
            if arm < MIN_LENGTH_MM:
                raise SuspkitInputError(
                    f"lies on the pivot axis {a}-{b}: the {what} has no lever arm",
                    source=corner.source, key=f"points.{p}")
    if corner.has_arb:
        lever = pts["arb_link_inner"] - pts["arb_pivot"]
        if math.hypot(lever[0], lever[2]) < MIN_LENGTH_MM:
            raise SuspkitInputError(
                "lies on the bar's axis (parallel to y through arb_pivot): no lever arm",
                source=corner.source, key="points.arb_link_inner")
