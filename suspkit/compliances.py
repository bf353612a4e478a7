"""The optional ``[bushings]`` table of a hardpoint file: the compliance of a
corner's chassis mounts and links, as typed data on the
:class:`~suspkit.hardpoints.Corner` (``corner.compliances``). A component
below :mod:`suspkit.hardpoints` (it imports only the validation helpers), so
reading a corner never imports the loads package.

```toml
[bushings]
lca_front = { radial_N_per_mm = 8000.0, axial_N_per_mm = 2000.0 }
lca_rear = { radial_N_per_mm = 3000.0, axial_N_per_mm = 800.0, torsional_Nm_per_deg = 2.0 }
tie_rod_N_per_mm = 20000.0      # axial stiffness of the tie rod / toe link
steering_N_per_mm = 15000.0     # rack along its axis (rack mounts, column, gear)
rod_N_per_mm = 40000.0          # push / pull rod
```

A bushing sits at a chassis pivot of an arm or rocker (``lca_front``, ``lca_rear``,
``uca_front``, ``uca_rear``, ``rocker_pivot``, ``rocker_axis``, any chassis
point of the type that ends no spring, damper or bar), at a strut's top mount
(``strut_top``), or at either end of a two-force link (``<link>_inner``,
``<link>_outer``: ``tie_rod_inner``, ``rod_outer``, a multilink's ten link
ends). At a pivot its frame is the pivot axis (the strut axis for the top
mount): ``radial_N_per_mm`` normal to it, ``axial_N_per_mm`` along it,
optional ``torsional_Nm_per_deg`` about it and ``conical_Nm_per_deg`` about
the normals. At a link end its frame is the link: a two-force link passes
only its axial force, so only ``axial_N_per_mm`` acts (in series with the
link's own rate); the radial rate is carried by nothing. Anything absent is
rigid, so a file without ``[bushings]`` keeps its kinematics exactly.
Stiffnesses must be > 0 (a torsional or conical rate may be 0: free). Units:
N/mm and N m/deg.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from suspkit.validation import Reader

LINK_KEYS = ("tie_rod_N_per_mm", "steering_N_per_mm", "rod_N_per_mm")
BUSHING_KEYS = ("radial_N_per_mm", "axial_N_per_mm", "torsional_Nm_per_deg",
                "conical_Nm_per_deg")
MAX_RATE = 1e9


@dataclass(frozen=True)
class Bushing:
    """One bushing (N/mm, N m/deg): at a chassis mount in its pivot-axis
    frame, at a two-force link's end in the link's (only the axial rate acts
    there; module doc)."""

    radial_N_per_mm: float
    axial_N_per_mm: float
    torsional_Nm_per_deg: float = 0.0
    conical_Nm_per_deg: float = 0.0


@dataclass(frozen=True)
class Compliances:
    """A corner's bushings (point -> :class:`Bushing`) and link axial
    stiffnesses (N/mm; None = rigid): the tie rod's, the steering system's
    (the rack along its axis), the push/pull rod's, and
    ``link_rates_N_per_mm`` (two-force link body -> N/mm) for any link of
    the corner's topology (a multilink's links)."""

    bushings: dict[str, Bushing]
    tie_rod_N_per_mm: float | None = None
    steering_N_per_mm: float | None = None
    rod_N_per_mm: float | None = None
    link_rates_N_per_mm: dict[str, float] = field(default_factory=dict)

    def link_N_per_mm(self, link: str) -> float | None:
        """The axial stiffness (N/mm) of the two-force link ``link`` (a body
        of the topology); None = rigid."""
        if link in self.link_rates_N_per_mm:
            return self.link_rates_N_per_mm[link]
        return {"tie_rod": self.tie_rod_N_per_mm, "rod": self.rod_N_per_mm}.get(link)

    @property
    def rigid(self) -> bool:
        return not self.bushings and not self.link_rates_N_per_mm \
            and self.tie_rod_N_per_mm is None \
            and self.steering_N_per_mm is None and self.rod_N_per_mm is None


#: points that end a force element, not a joint: no bushing there
FORCE_ENDS = ("spring_inner", "spring_outer", "damper_inner", "damper_outer")
#: the anti-roll bar's points: its lever is held in the compliant model
BAR_POINTS = ("arb_link_outer", "arb_link_inner", "arb_pivot")
#: rigid: no [bushings] table
RIGID = Compliances({})


def compliances_of(corner) -> Compliances:
    """The ``[bushings]`` of a :class:`~suspkit.hardpoints.Corner` (rigid
    when its file has none)."""
    return corner.compliances or RIGID


def link_ends(points) -> list[str]:
    """The two-force link ends by the templates' naming: both ``X_inner``
    and ``X_outer`` points of the corner (``tie_rod``, ``rod``, a
    multilink's links), not the spring's, damper's or bar's."""
    names = [p for p in points if p not in FORCE_ENDS and p not in BAR_POINTS]
    return [p for p in names
            if p.endswith(("_inner", "_outer"))
            and f"{p.rsplit('_', 1)[0]}_inner" in points
            and f"{p.rsplit('_', 1)[0]}_outer" in points]


def bushing_places(points, chassis_points) -> list[str]:
    """Where a ``[bushings]`` entry may sit (module doc): the type's chassis
    points that are joints (no force element's end, not the bar's), then
    the two-force link ends."""
    ends = link_ends(points)
    pivots = [p for p in chassis_points if p in points and p not in FORCE_ENDS
              and p not in BAR_POINTS and p not in ends]
    return pivots + ends


def read_compliances(read: Reader, table: dict, points: dict, *, steered: bool,
                     has_rocker: bool, chassis_points=()) -> Compliances:
    """Validate a ``[bushings]`` table against the corner's points and its
    type's ``chassis_points``."""
    allowed = bushing_places(points, chassis_points) + list(LINK_KEYS)
    for key in table:
        if key in LINK_KEYS or key in allowed:
            continue
        where = ("is not a chassis pivot, top mount or link end" if key in points
                 else "is not a point of this corner")
        read.fail(f"bushings.{key}", f"{where}: bushings go on "
                  f"{', '.join(p for p in allowed if p not in LINK_KEYS)} "
                  f"(or give {', '.join(LINK_KEYS)})")
    bushings = {}
    for key, value in table.items():
        if key in LINK_KEYS:
            continue
        prefix = f"bushings.{key}"
        if not isinstance(value, dict):
            read.fail(prefix, "must be a table of radial_N_per_mm, axial_N_per_mm, ...")
        read.keys(value, BUSHING_KEYS, prefix, required=("radial_N_per_mm", "axial_N_per_mm"))
        bushings[key] = Bushing(
            read.positive(value, "radial_N_per_mm", prefix, bounds=(0.0, MAX_RATE)),
            read.positive(value, "axial_N_per_mm", prefix, bounds=(0.0, MAX_RATE)),
            *(read.number(value, k, prefix, required=False, default=0.0,
                          bounds=(0.0, MAX_RATE)) for k in BUSHING_KEYS[2:]))
    links = {k: read.positive(table, k, "bushings", required=False, bounds=(0.0, MAX_RATE))
             for k in LINK_KEYS}
    if links["steering_N_per_mm"] is not None and not steered:
        read.fail("bushings.steering_N_per_mm", "the corner is not steered (steered = false)")
    if links["rod_N_per_mm"] is not None and not has_rocker:
        read.fail("bushings.rod_N_per_mm", "the corner has no push or pull rod")
    return Compliances(bushings, **links)
