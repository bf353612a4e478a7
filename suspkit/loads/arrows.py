"""Force arrows of a loaded state as plain segments, for the viewer (and any
other drawing): each two-force member colored by tension (red) or
compression (blue), an arrow of the force on the chassis at each pickup
(black) and of the tire force at the contact point (green), lengths to one
scale. ISO frame, mm; no drawing library here."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspkit.loads.results import MemberForces, member_ends

TENSION_RGB = (192, 57, 43)
COMPRESSION_RGB = (36, 113, 163)
PICKUP_RGB = (20, 20, 20)
TIRE_RGB = (39, 174, 96)
HEAD_FRACTION = 0.2       # arrow head length / arrow length
HEAD_SPREAD = 0.35        # head half-width / head length


@dataclass(frozen=True)
class Arrows:
    """Segments (N, 2, 3) mm with colors (N, 3) 0..255 and a name per segment."""

    segments_mm: np.ndarray
    colors: np.ndarray
    names: tuple[str, ...]


def _arrow(start: np.ndarray, vector: np.ndarray) -> list[np.ndarray]:
    """Shaft and two head strokes of an arrow from ``start`` along ``vector``."""
    end = start + vector
    length = float(np.linalg.norm(vector))
    if length == 0.0:
        return []
    d = vector / length
    side = np.cross(d, [0.0, 0.0, 1.0] if abs(d[2]) < 0.9 else [1.0, 0.0, 0.0])
    side /= np.linalg.norm(side)
    head = HEAD_FRACTION * length
    back = end - head * d
    return [np.array([start, end]), np.array([end, back + HEAD_SPREAD * head * side]),
            np.array([end, back - HEAD_SPREAD * head * side])]


def force_arrows(loads: MemberForces, points_mm: dict[str, np.ndarray],
                 mm_per_N: float) -> Arrows:
    """The arrows of one loaded state (rigid statics or the compliant
    equilibrium): members between their ends, pickup and tire forces from
    their points, ``mm_per_N`` long per newton."""
    segments, colors, names = [], [], []

    def add(name: str, parts: list[np.ndarray], rgb: tuple[int, int, int]) -> None:
        for k, part in enumerate(parts):
            segments.append(part)
            colors.append(rgb)
            names.append(f"{name}.{k}")

    for member, value in loads.members_N.items():
        if value == 0.0:
            continue
        a, b = member_ends(member)
        add(member, [np.array([points_mm[a], points_mm[b]])],
            TENSION_RGB if value > 0.0 else COMPRESSION_RGB)
    for point, jf in loads.chassis_pickups.items():
        add(point, _arrow(jf.position_mm, jf.force_N * mm_per_N), PICKUP_RGB)
    add("tire", _arrow(points_mm["contact"], loads.load.force_N * mm_per_N), TIRE_RGB)
    return Arrows(np.array(segments).reshape(-1, 2, 3), np.array(colors, dtype=np.uint8)
                  .reshape(-1, 3), tuple(names))
