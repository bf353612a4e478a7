"""What the viewer draws of a dependent axle (an axle file, docs/axles.md),
built from one state of its main-path solve
(:class:`suspkit.linkage.dependent.DependentMotion`): pure data, no viser.

Everything comes from the axle's template (:mod:`suspkit.linkage.axle_templates`)
and the file's links, never from its type name:

- ``tubes``: every two-force link of the file (lower, upper, Panhard rod; the
  parallel 4-link's real upper links) and of the template (the Watt rods),
  each between its two solved end points; the template's ``members`` (the
  axle tube between the wheel centers, the Watt rocker's arms, the A-arm's
  legs, the twist beam's arms and cross beam); a bracket from a body's drawn
  members to each point that body carries off them (a link's axle end, a
  spring seat, the Watt pivot on the axle); each damper (body and shaft);
  the contact patches;
- ``coils``: the springs, seat to seat;
- ``joints``: a sphere on every point of the file, dark where it stays on the
  chassis (a chassis point or a pivot on a joint to the chassis), light where
  it moves;
- ``wheels``: both wheel centers with the solved spin axes (static camber and
  toe turned with the wheel's body);
- ``lines``: the spin axes, the hinge axes of the template's revolute joints,
  the ground line between the contacts and each contact's line to the roll
  center;
- ``markers``: the contact points and the roll center (the motion's
  ``roll_center_y_mm`` / ``_z_mm`` in the plane x = the design wheel centers' x).

Frame ISO 8855 vehicle frame (x forward, y left, z up), body fixed, mm.
"""

from __future__ import annotations

import numpy as np

from suspkit.linkage.axle_templates import variant_elements
from suspkit.linkage.topology import CHASSIS
from suspkit.suspension_types import Joint
from suspkit.web.scene import (
    _ON_MEMBER_MM,
    CHASSIS_JOINT,
    JOINT_RADIUS_MM,
    MARKER_RADIUS_MM,
    MOVING_JOINT,
    PATCH,
    PATCH_THICKNESS_MM,
    PIVOT_AXIS,
    RC_COLOR,
    ROD,
    ROLE_STYLE,
    SPRING,
    TUBE_RADIUS_MM,
    UPRIGHT,
    Scene,
    Wheels,
    _closest_on_segment,
    _segments,
    _spheres,
    coil_radius_mm,
    contact_point,
    damper_tubes,
)

SIDES = ("left", "right")
GROUND_LINE = (20, 20, 20)


def roll_center_point_mm(solver, motion, i: int) -> np.ndarray:
    """The roll center of state ``i`` as a point (3,) mm: the motion's
    ``roll_center_y_mm`` / ``_z_mm`` in the plane x = the design wheel centers' x
    (where the solve places it)."""
    x = 0.5 * (solver.points["wc_left"][0] + solver.points["wc_right"][0])
    return np.array([x, motion.roll_center_y_mm[i], motion.roll_center_z_mm[i]])


def _fixed_points(solver) -> set[str]:
    """Points that stay on the chassis: carried by it, or the pivot or a hinge-axis
    point of a joint to it."""
    body = solver.topology.point_body
    fixed = {name for name in solver.points if body[name] == CHASSIS}
    for e in variant_elements(solver.axle, solver.template):
        if isinstance(e, Joint) and e.parent == CHASSIS:
            fixed |= {e.at, *(a for a in e.axis if a in solver.points)}
    return fixed


def dependent_scene(solver, motion, i: int = 0, prefix: str = "axle") -> Scene:
    """The primitives of state ``i`` of ``motion``, solved by ``solver`` (a
    :class:`~suspkit.linkage.dependent.DependentAxle`); names ``prefix + "/" +
    primitive`` (module docstring)."""
    axle, template, topology = solver.axle, solver.template, solver.topology
    pts = {name: np.asarray(p[i], dtype=float) for name, p in motion.points_mm.items()}
    design = solver.points
    tubes = []
    file_links = {link.name for link in axle.links}
    arm, arm_color = ROLE_STYLE["arm"]
    for link in axle.links:
        tubes.append((link.name, pts[link.body_point], pts[link.axle_point],
                      TUBE_RADIUS_MM[arm], arm_color))
    for spec in topology.links:          # the template's own links (not its equivalents)
        if spec.body not in file_links and not (spec.inner + spec.outer).startswith("~"):
            tubes.append((spec.body, pts[spec.inner], pts[spec.outer], TUBE_RADIUS_MM["link"],
                          ROD))
    members: dict[str, list[tuple[str, str]]] = {}
    for name, body, a, b, role in template.members:
        tube, color = ROLE_STYLE[role]
        tubes.append((name, pts[a], pts[b], TUBE_RADIUS_MM[tube], color))
        members.setdefault(body, []).append((a, b))
    # brackets: from a moving body's drawn members to the moving points it carries
    # off them (a point that stays on the chassis needs none), and to the pivots
    # of the bodies jointed to it
    fixed = _fixed_points(solver)
    mounted = [(name, topology.point_body[name]) for name in design if not name.startswith("~")]
    mounted += [(e.at, e.parent) for e in variant_elements(axle, template)
                if isinstance(e, Joint) and e.parent in members]
    for point, body in mounted:
        if point in fixed:
            continue
        ends = [_closest_on_segment(pts[point], pts[a], pts[b]) for a, b in members.get(body, ())]
        if ends:
            end = min(ends, key=lambda q: float(np.linalg.norm(q - pts[point])))
            if np.linalg.norm(end - pts[point]) > _ON_MEMBER_MM:
                tubes.append((f"bracket_{point}", pts[point], end, TUBE_RADIUS_MM["bracket"],
                              arm_color))
    coils, lines, markers, contacts = [], [], [], {}
    spin = {side: np.asarray(getattr(motion, f"spin_axis_{side}")[i], dtype=float)
            for side in SIDES}
    for side in SIDES:
        ends = (f"damper_body_{side}", f"damper_axle_{side}")
        if all(e in pts for e in ends):
            tubes += damper_tubes(f"damper_{side}", pts[ends[0]], pts[ends[1]],
                                  np.linalg.norm(design[ends[0]] - design[ends[1]]))
        seats = (f"spring_body_{side}", f"spring_axle_{side}")
        if all(e in pts for e in seats):
            coils.append((f"spring_{side}", pts[seats[0]], pts[seats[1]],
                          coil_radius_mm(np.linalg.norm(design[seats[0]] - design[seats[1]])),
                          SPRING))
        center = pts[f"wc_{side}"]
        contact = contact_point(center, spin[side], axle.wheel_radius_mm)
        contacts[side] = contact
        tubes.append((f"contact_patch_{side}", contact - [0.0, 0.0, PATCH_THICKNESS_MM],
                      contact, 0.6 * axle.wheel_width_mm, PATCH))
        lines.append((f"spin_axis_{side}", center,
                      center + 0.75 * axle.wheel_radius_mm * spin[side], 0.0, UPRIGHT))
        markers.append((f"contact_{side}", contact, MARKER_RADIUS_MM, (20, 20, 20)))
    rc = roll_center_point_mm(solver, motion, i)
    for e in variant_elements(axle, template):       # the hinges' axes
        if isinstance(e, Joint) and e.kind == "revolute" and len(e.axis) == 2:
            lines.append((f"{e.body}_axis", pts[e.axis[0]], pts[e.axis[1]], 0.0, PIVOT_AXIS))
    lines.append(("ground_line", contacts["left"], contacts["right"], 0.0, GROUND_LINE))
    lines += [(f"contact_rc_{side}", contacts[side], rc, 0.0, RC_COLOR) for side in SIDES]
    markers.append(("roll_center", rc, MARKER_RADIUS_MM, RC_COLOR))
    joints = [(name, pts[name], JOINT_RADIUS_MM,
               CHASSIS_JOINT if name in fixed else MOVING_JOINT) for name in axle.points_mm]
    wheels = Wheels(tuple(f"{prefix}/wheel_{side}" for side in SIDES),
                    np.array([pts[f"wc_{side}"] for side in SIDES]),
                    np.array([spin[side] for side in SIDES]),
                    np.full(2, axle.wheel_radius_mm), np.full(2, axle.wheel_width_mm))

    def named(rows):
        return [(f"{prefix}/{row[0]}", *row[1:]) for row in rows]

    return Scene(tubes=_segments(named(tubes)), coils=_segments(named(coils)),
                 joints=_spheres(named(joints)), wheels=wheels,
                 lines=_segments(named(lines)), markers=_spheres(named(markers)))
