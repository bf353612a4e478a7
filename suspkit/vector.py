"""Small vector helpers shared by the linkage, the metrics and the sweeps."""

from __future__ import annotations

import math

import numpy as np


def cross(a, b):
    """a x b along the last axis of arrays (or :class:`~suspkit.jet.Jet`
    numbers): np.cross's products and differences, bit for bit, without its
    per-call axis handling (it costs several times more on the (3,) and (N, 3)
    arrays of a sweep)."""
    if isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.ndim == b.ndim == 1:
        a0, a1, a2 = a.tolist()
        b0, b1, b2 = b.tolist()
        return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def norm(v, axis=None, keepdims=False):
    """Euclidean length of a vector, or of each row along ``axis``: exactly
    np.linalg.norm's value (the square root of v . v, or of the summed
    squares along the axis) without its dispatch on plain arrays; Jets go
    through np.linalg.norm."""
    if isinstance(v, np.ndarray):
        if axis is None and v.ndim == 1:
            return math.sqrt(v.dot(v))
        if axis is not None:
            return np.sqrt(np.add.reduce(v * v, axis=axis, keepdims=keepdims))
    return np.linalg.norm(v, axis=axis, keepdims=keepdims)
