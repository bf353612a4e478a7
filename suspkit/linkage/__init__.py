"""Closed-loop suspension linkages on Pinocchio: topology per suspension type,
model assembly, the Newton solver with continuation, the solved motion of a
corner, the axle of two mirrored corners, and the dependent axle (one
mechanism carrying both wheels, :mod:`suspkit.linkage.dependent`).

The names below are imported on first use (PEP 562), so that importing one
submodule (a corner's solver) does not load the others (the dependent axle's
templates and mechanism)."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from suspkit.hardpoints import Corner
    from suspkit.linkage.solver import Linkage

_WHERE = {"Axle": "axle", "AxleMotion": "axle", "DependentAxle": "dependent",
          "DependentMotion": "dependent", "axle_roll_values": "dependent", "Motion": "motion",
          "State": "motion", "Linkage": "solver"}


def __getattr__(name: str):
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{_WHERE[name]}"), name)
    globals()[name] = value
    return value


def build_linkage(corner: Corner) -> Linkage:
    """The Pinocchio linkage of one corner (left, or ``corner.mirrored()``)."""
    from suspkit.linkage.solver import Linkage

    return Linkage(corner)


__all__ = ["Axle", "AxleMotion", "DependentAxle", "DependentMotion", "Linkage", "Motion",
           "State", "axle_roll_values", "build_linkage"]
