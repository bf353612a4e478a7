"""Where a study's variables put the corner's points, and the exact
derivative of those positions by the variables.

A translation variable moves each of its points by ``sign * value`` (mm)
along its direction (``signs`` +1 by default; [1, -1] moves two pivots
opposite, symmetric about their midpoint). A rotation variable turns its
points by ``value`` (deg, right-handed) about its axis through its center
(mm, fixed in the file's frame), so an arm's pivot axis moves as a line.
The variables apply in file order, each to the points as the ones before
left them. ISO 8855 frame, mm, deg."""

from __future__ import annotations

import numpy as np


def _rotation(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """Rodrigues' rotation matrix about the unit ``axis``."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]],
                  [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle_rad) * k + (1.0 - np.cos(angle_rad)) * k @ k


def moved_points(variables, base: dict[str, np.ndarray], x
                 ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """(position of every moved point (mm), its derivative (3, n_variables)
    by the variables: mm per mm or mm per deg)."""
    x = np.asarray(x, dtype=float)
    positions: dict[str, np.ndarray] = {}
    slopes: dict[str, np.ndarray] = {}
    for k, (var, value) in enumerate(zip(variables, x, strict=True)):
        axis = np.array(var.direction)
        if var.kind == "rotate":
            turn = _rotation(axis, np.radians(value))
            center = np.array(var.center_mm)
        for point, sign in zip(var.points, var.signs, strict=True):
            p = positions.get(point, np.array(base[point], dtype=float))
            d = slopes.get(point, np.zeros((3, len(x))))
            if var.kind == "rotate":
                p = center + turn @ (p - center)
                d = turn @ d
                d[:, k] += np.radians(1.0) * np.cross(axis, p - center)
            else:
                p = p + sign * value * axis
                d = d.copy()
                d[:, k] += sign * axis
            positions[point], slopes[point] = p, d
    return positions, slopes
