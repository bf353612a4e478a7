"""What the viewer draws, built from solved states: pure data, no viser.

Every position is in the ISO vehicle frame (x forward, y left, z up) in mm,
taken straight from the solved state's ``points_mm`` (no re-derivation), so a
joint sphere sits exactly on its hardpoint and a tube runs exactly between two
hardpoints. A scene is a fixed set of primitives per corner type (same names
and order for every state), so the renderer can send poses only.

Primitives:
- ``tubes``: arms, links, upright, push/pull rod, rocker, damper, brackets;
- ``coils``: springs (length follows the travel);
- ``joints``: spheres on the hardpoints (chassis points dark, moving points light);
- ``wheels``: wheel center + unit outboard spin axis (true camber and toe);
- ``lines``: construction lines (steering axis to the ground, scrub/trail
  offset in the ground plane, pivot axes, spin axis, contact -> front-view IC
  -> roll center);
- ``markers``: contact point, steering-axis ground point, IC, roll center
  (the contact patch is a flat tube, top face at the contact point).
A NaN position means "not drawn in this state" (an IC at infinity).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.suspension_types import RACK_POINTS, Joint
from suspkit.web.geometry import line_at_height

ARM = (66, 126, 204)
UPRIGHT = (222, 128, 44)
STEER = (60, 170, 92)
SPRING = (232, 200, 40)
DAMPER = (150, 152, 162)
ROD = (176, 64, 160)
ARB = (120, 84, 204)
CHASSIS_JOINT = (34, 34, 38)
MOVING_JOINT = (236, 236, 236)
STEER_AXIS = (210, 40, 40)
IC_LINE = (40, 150, 210)
RC_COLOR = (230, 30, 120)
PIVOT_AXIS = (120, 120, 120)
PATCH = (88, 88, 96)
PATCH_THICKNESS_MM = 1.5  # contact patch: a flat disc just under the contact point

TUBE_RADIUS_MM = {"arm": 9.0, "link": 6.0, "upright": 12.0, "damper_body": 16.0,
                  "damper_shaft": 6.0, "bracket": 5.0, "axle": 30.0}
JOINT_RADIUS_MM = 13.0
MARKER_RADIUS_MM = 16.0

# Tube kind and colour of each member role of the type descriptions.
ROLE_STYLE = {"arm": ("arm", ARM), "steer": ("link", STEER), "rod": ("link", ROD),
              "rocker": ("arm", ROD), "arb": ("link", ARB), "arb_lever": ("arm", ARB),
              "axle": ("axle", UPRIGHT)}
_ON_MEMBER_MM = 0.5   # a link end this close to its body's drawn members needs no bracket
_DAMPER_BODY_FRACTION = 0.55  # damper body length / design eye-to-eye length


@dataclass(frozen=True)
class Segments:
    """N straight primitives: names, start/end (N, 3) mm, radius (N,) mm, colour (N, 3)."""

    names: tuple[str, ...]
    start_mm: np.ndarray
    end_mm: np.ndarray
    radius_mm: np.ndarray
    color: np.ndarray


@dataclass(frozen=True)
class Spheres:
    """N spheres: names, center (N, 3) mm (NaN = hidden), radius (N,) mm, colour (N, 3)."""

    names: tuple[str, ...]
    center_mm: np.ndarray
    radius_mm: np.ndarray
    color: np.ndarray


@dataclass(frozen=True)
class Wheels:
    """N wheels: center (N, 3) mm, unit outboard spin axis (N, 3), radius and width (N,) mm."""

    names: tuple[str, ...]
    center_mm: np.ndarray
    spin_axis: np.ndarray
    radius_mm: np.ndarray
    width_mm: np.ndarray


@dataclass(frozen=True)
class Scene:
    """Everything drawn for one state of one or more corners (see module docstring)."""

    tubes: Segments
    coils: Segments
    joints: Spheres
    wheels: Wheels
    lines: Segments
    markers: Spheres


@dataclass(frozen=True)
class DesignState:
    """The design pose of a corner in the shape of a solved ``State``.

    ``points_mm`` holds every hardpoint plus ``wheel_center`` and ``contact``
    (the lowest point of the rim circle in the wheel plane).
    """

    points_mm: dict
    spin_axis: np.ndarray
    closure_residual_mm: float = 0.0
    steering_axis_mm: tuple[np.ndarray, np.ndarray] | None = None

    @classmethod
    def of(cls, corner) -> DesignState:
        """The file's points; the steering axis from the linkage at design (its
        twist definition, :func:`suspkit.linkage.motion.steering_axes`)."""
        from suspkit.linkage import build_linkage

        axis = corner.spin_axis_design()
        center = np.asarray(corner.wheel_center_mm, dtype=float)
        contact = contact_point(center, axis, corner.wheel_radius_mm)
        points = {k: np.asarray(v, dtype=float) for k, v in corner.points.items()}
        points.update(wheel_center=center, contact=contact)
        steering = build_linkage(corner).solve_path(0.0)[0].steering_axis_mm
        return cls(points_mm=points, spin_axis=axis, steering_axis_mm=steering)


def contact_point(center_mm: np.ndarray, spin_axis: np.ndarray, radius_mm: float
                  ) -> np.ndarray:
    """The lowest point (3,) mm of the rim circle of radius ``radius_mm`` about
    ``center_mm`` in the plane normal to the unit ``spin_axis`` (the drawn contact)."""
    down = np.array([0.0, 0.0, -1.0])
    in_plane = down - spin_axis * (down @ spin_axis)
    return center_mm + radius_mm * in_plane / np.linalg.norm(in_plane)


def damper_tubes(name: str, base: np.ndarray, tip: np.ndarray, design_length_mm: float
                 ) -> list[tuple]:
    """A damper as a body of fixed length hanging from ``base`` (a fraction of
    its design eye-to-eye length) and a shaft from ``tip`` sliding in it: two
    tube rows ``name + "_body"`` / ``"_shaft"`` (mm)."""
    body_len = _DAMPER_BODY_FRACTION * design_length_mm
    direction = (tip - base) / np.linalg.norm(tip - base)
    return [(f"{name}_body", base, base + body_len * direction, TUBE_RADIUS_MM["damper_body"],
             DAMPER),
            (f"{name}_shaft", tip, base + 0.5 * body_len * direction,
             TUBE_RADIUS_MM["damper_shaft"], DAMPER)]


def coil_radius_mm(design_length_mm: float) -> float:
    """The drawn coil radius of a spring of this design length (mm)."""
    return float(np.clip(0.1 * design_length_mm, 22.0, 45.0))


def _segments(rows) -> Segments:
    rows = list(rows)
    if not rows:
        empty = np.zeros((0, 3))
        return Segments((), empty, empty, np.zeros(0), np.zeros((0, 3), dtype=np.uint8))
    names, start, end, radius, color = zip(*rows, strict=True)
    return Segments(tuple(names), np.array(start, dtype=float), np.array(end, dtype=float),
                    np.array(radius, dtype=float), np.array(color, dtype=np.uint8))


def _spheres(rows) -> Spheres:
    rows = list(rows)
    if not rows:
        return Spheres((), np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3), dtype=np.uint8))
    names, center, radius, color = zip(*rows, strict=True)
    return Spheres(tuple(names), np.array(center, dtype=float), np.array(radius, dtype=float),
                   np.array(color, dtype=np.uint8))


def _closest_on_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    t = np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)
    return a + t * ab


def _bracket_end(kind, pts: dict, point: str, body: str) -> np.ndarray | None:
    """Closest point, on the body's drawn members, to a link end carried by that body."""
    best = None
    for a, b in kind.body_members.get(body, ()):
        if a in pts and b in pts:
            q = _closest_on_segment(pts[point], pts[a], pts[b])
            if best is None or np.linalg.norm(q - pts[point]) < np.linalg.norm(best - pts[point]):
                best = q
    return best


def _nan3() -> np.ndarray:
    return np.full(3, np.nan)


def steering_axis_top(corner, state) -> np.ndarray:
    """The drawn upper end of the steering axis (the state's
    ``steering_axis_mm``, its twist definition): the axis' point at the height
    of the top of the tire; NaN where there is none (a trailing arm without a
    toe link)."""
    if state.steering_axis_mm is None:
        return _nan3()
    point, direction = state.steering_axis_mm
    height = state.points_mm["wheel_center"][2] + corner.wheel_radius_mm
    return point + direction * ((height - point[2]) / direction[2])


def _design(corner, name: str) -> np.ndarray:
    return corner.wheel_center_mm if name == "wheel_center" else corner.points[name]


def corner_scene(corner, state, prefix: str, ic_mm: np.ndarray | None = None,
                 rc_mm: np.ndarray | None = None) -> Scene:
    """The primitives of one corner at a solved state.

    ``corner`` gives the topology and design sizes (the left corner or its
    mirror), ``state`` the positions (``points_mm``, ``spin_axis``). ``ic_mm``
    is the front-view instant center and ``rc_mm`` the axle's roll center,
    both in the vehicle frame (mm); None (or NaN) when not drawn. Names are
    ``prefix + "/" + primitive``.
    """
    pts = state.points_mm
    design = corner.points
    kind = corner.kind
    tubes = []
    for member in kind.members:
        if member.start in pts and member.end in pts:   # optional members where present
            tube, color = ROLE_STYLE[member.role]
            tubes.append((member.name, pts[member.start], pts[member.end],
                          TUBE_RADIUS_MM[tube], color))
    for a, b in kind.upright_outline:     # where present and not one point (links met)
        if a in pts and b in pts and not np.array_equal(_design(corner, a), _design(corner, b)):
            tubes.append((f"upright_{a}_{b}", pts[a], pts[b], TUBE_RADIUS_MM["upright"],
                          UPRIGHT))
    for point, body in sorted(corner.attach.items()):
        end = _bracket_end(kind, pts, point, body) if point in pts else None
        if end is not None and np.linalg.norm(end - pts[point]) > _ON_MEMBER_MM:
            tubes.append((f"bracket_{point}", pts[point], end, TUBE_RADIUS_MM["bracket"], ARM))
    if "arb_pivot" in pts:
        pivot = pts["arb_pivot"]
        tubes.append(("arb_bar", pivot, pivot * np.array([1.0, 0.0, 1.0]),
                      TUBE_RADIUS_MM["arm"], ARB))

    # Damper: a body of fixed length and a shaft sliding in it. The body hangs
    # from the type's damper_body_end (the chassis end, except on a strut,
    # whose body is clamped to the upright and whose shaft runs up to the top mount).
    body_end = kind.damper_body_end
    shaft_end = "damper_outer" if body_end == "damper_inner" else "damper_inner"
    tubes += damper_tubes("damper", pts[body_end], pts[shaft_end],
                          np.linalg.norm(design["damper_outer"] - design["damper_inner"]))
    coil_radius = coil_radius_mm(np.linalg.norm(design["spring_outer"] - design["spring_inner"]))
    coils = [("spring", pts["spring_inner"], pts["spring_outer"], coil_radius, SPRING)]

    body_fixed = set(kind.chassis_points + RACK_POINTS)  # the rack end moves only with the rack
    joints = [(name, pts[name], JOINT_RADIUS_MM,
               CHASSIS_JOINT if name in body_fixed else MOVING_JOINT)
              for name in corner.points]

    contact = pts["contact"]
    tubes.append(("contact_patch", contact - [0.0, 0.0, PATCH_THICKNESS_MM], contact,
                  0.6 * corner.wheel_width_mm, PATCH))
    upper = steering_axis_top(corner, state)
    ground = None
    if state.steering_axis_mm is not None and np.all(np.isfinite(upper)):
        ground = line_at_height(state.steering_axis_mm[0], upper, contact[2])
    ground = _nan3() if ground is None else ground
    ic = _nan3() if ic_mm is None else np.asarray(ic_mm, dtype=float)
    rc = _nan3() if rc_mm is None else np.asarray(rc_mm, dtype=float)
    lines = [
        ("steering_axis", upper, ground, 0.0, STEER_AXIS),
        ("scrub_trail", ground, contact, 0.0, STEER_AXIS),
        ("spin_axis", pts["wheel_center"],
         pts["wheel_center"] + 0.75 * corner.wheel_radius_mm * state.spin_axis, 0.0, UPRIGHT),
        ("contact_ic", contact, ic, 0.0, IC_LINE),
        ("ic_rc", ic, rc, 0.0, RC_COLOR),
    ]
    for joint in kind.active(corner.points, corner.steered):  # the hinges' axes
        if isinstance(joint, Joint) and joint.kind == "revolute" and len(joint.axis) == 2:
            a, b = joint.axis
            lines.append((f"{joint.body}_axis", pts[a], pts[b], 0.0, PIVOT_AXIS))
    markers = [
        ("contact", contact, MARKER_RADIUS_MM, (20, 20, 20)),
        ("steering_axis_ground", ground, 0.6 * MARKER_RADIUS_MM, STEER_AXIS),
        ("front_view_ic", ic, MARKER_RADIUS_MM, IC_LINE),
    ]
    wheels = Wheels((f"{prefix}/wheel",), pts["wheel_center"][None, :].astype(float),
                    np.asarray(state.spin_axis, dtype=float)[None, :],
                    np.array([corner.wheel_radius_mm]), np.array([corner.wheel_width_mm]))

    def named(rows):
        return [(f"{prefix}/{row[0]}", *row[1:]) for row in rows]

    return Scene(tubes=_segments(named(tubes)), coils=_segments(named(coils)),
                 joints=_spheres(named(joints)), wheels=wheels,
                 lines=_segments(named(lines)), markers=_spheres(named(markers)))


def concat(scenes: list[Scene], extra_markers: Spheres | None = None) -> Scene:
    """Join several scenes (corners, axles) into one, in order."""
    def cat_segments(parts):
        return Segments(sum((p.names for p in parts), ()),
                        np.concatenate([p.start_mm for p in parts]),
                        np.concatenate([p.end_mm for p in parts]),
                        np.concatenate([p.radius_mm for p in parts]),
                        np.concatenate([p.color for p in parts]))

    def cat_spheres(parts):
        return Spheres(sum((p.names for p in parts), ()),
                       np.concatenate([p.center_mm for p in parts]),
                       np.concatenate([p.radius_mm for p in parts]),
                       np.concatenate([p.color for p in parts]))

    markers = [s.markers for s in scenes] + ([extra_markers] if extra_markers else [])
    wheels = [s.wheels for s in scenes]
    return Scene(
        tubes=cat_segments([s.tubes for s in scenes]),
        coils=cat_segments([s.coils for s in scenes]),
        joints=cat_spheres([s.joints for s in scenes]),
        wheels=Wheels(sum((w.names for w in wheels), ()),
                      np.concatenate([w.center_mm for w in wheels]),
                      np.concatenate([w.spin_axis for w in wheels]),
                      np.concatenate([w.radius_mm for w in wheels]),
                      np.concatenate([w.width_mm for w in wheels])),
        lines=cat_segments([s.lines for s in scenes]),
        markers=cat_spheres(markers),
    )


def axle_scene(left_corner, left_state, right_corner, right_state, prefix: str = "axle",
               ic_left_mm=None, ic_right_mm=None, rc_mm=None) -> Scene:
    """Both corners of an axle plus its roll-center marker (``rc_mm``, NaN/None = hidden).

    ``right_corner`` is ``left_corner.mirrored()`` (or its edited copy);
    each state comes from the linkage of its own corner.
    """
    rc = _nan3() if rc_mm is None else np.asarray(rc_mm, dtype=float)
    left = corner_scene(left_corner, left_state, f"{prefix}/left", ic_left_mm, rc)
    right = corner_scene(right_corner, right_state, f"{prefix}/right", ic_right_mm, rc)
    rc_marker = _spheres([(f"{prefix}/roll_center", rc, MARKER_RADIUS_MM, RC_COLOR)])
    return concat([left, right], rc_marker)
