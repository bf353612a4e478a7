"""The sweeps a study's curve targets are on: ``bump`` (both wheels in
parallel travel, over ``travel_mm``), ``roll`` (body roll at zero heave, the
left wheel up for + roll, over ``roll_deg``) and ``steer`` (rack travel at
design ride height, over ``rack_mm``), with the sweep modules' own column
names (:mod:`suspkit.sweep`; roll and steer columns name both wheels,
``camber_ground_deg_left``, ``road_wheel_left_deg``, ``ackermann_pct``, ...).
Roll and steer columns of a candidate come with their exact derivatives by
the variables (:func:`~suspkit.study.sensitivity.roll_sensitivity`,
:func:`~suspkit.study.sensitivity.steer_sensitivity`). ISO 8855, mm, deg."""

from __future__ import annotations

import numpy as np

from suspkit import sweep
from suspkit.hardpoints import Corner
from suspkit.linkage.axle import Axle
from suspkit.study.sensitivity import (
    NOT_DIFFERENTIATED,
    bump_sensitivity,
    roll_sensitivity,
    steer_sensitivity,
)

#: |d column / d coordinate| below which no hardpoint moves a column (column units per mm)
FIXED_TOLERANCE = 1e-9

#: sweep -> (its input column, unit)
INPUTS = {"bump": ("travel_mm", "mm"), "roll": ("roll_deg", "deg"), "steer": ("rack_mm", "mm")}


def columns_of(kind: str, corner: Corner, inputs: np.ndarray, wheelbase_mm: float | None
               ) -> dict[str, np.ndarray]:
    """The ``kind`` sweep's columns of ``corner`` at ``inputs`` (a fresh
    solve: the start and reference curves)."""
    if kind == "bump":
        return dict(sweep.bump_sweep(corner, inputs).columns)
    if kind == "roll":
        return dict(sweep.roll_sweep(corner, inputs).columns)
    return dict(sweep.steer_sweep(corner, inputs, 0.0, wheelbase_mm).columns)


def target_columns(kind: str, corner: Corner, inputs: np.ndarray,
                   wheelbase_mm: float | None) -> list[str]:
    """The columns a target on the ``kind`` sweep may name (not its inputs
    or diagnostics)."""
    skip = (*NOT_DIFFERENTIATED, INPUTS[kind][0])
    return [c for c in columns_of(kind, corner, inputs[:2], wheelbase_mm)
            if c not in skip and not c.startswith("closure_residual_mm")]


def candidate_rows(kind: str, axle: Axle, inputs: np.ndarray, wheelbase_mm: float | None,
                   seeds: np.ndarray | None) -> tuple[dict[str, np.ndarray], dict | None]:
    """(columns, their derivatives (N, K) by the variables when ``seeds``
    (P, K) are given) of the roll or steer sweep of the candidate ``axle``."""
    if seeds is not None:
        corner = axle.left_corner
        sens = (roll_sensitivity(corner, inputs, seeds, axle) if kind == "roll" else
                steer_sensitivity(corner, inputs, 0.0, wheelbase_mm, seeds, axle))
        return ({c: sens.values[:, k] for k, c in enumerate(sens.columns)},
                {c: sens.derivative[:, k] for k, c in enumerate(sens.columns)})
    if kind == "roll":
        return sweep._roll_columns(axle, axle.solve_heave_roll(0.0, inputs)), None
    motion = axle.solve(np.zeros(len(inputs)), rack_mm=inputs)
    return sweep.steer_columns(axle.left_corner, axle.right_corner, motion, wheelbase_mm), None


def fixed_at_design(kind: str, corner: Corner, wheelbase_mm: float | None) -> set[str]:
    """The columns of the ``kind`` sweep that no hardpoint coordinate moves at
    its design state (travel, roll or rack 0): by construction the file's
    static camber and toe, the zero changes (half-track, wheelbase, rocker),
    the roll center's lateral position of a symmetric axle, ... (their exact
    derivatives by every coordinate vanish there)."""
    x = np.array([0.0, 1.0])          # a second state: the steer sweep is not mirrored
    sens = (bump_sensitivity(corner, x) if kind == "bump" else roll_sensitivity(corner, x)
            if kind == "roll" else steer_sensitivity(corner, x, 0.0, wheelbase_mm))
    points = [j for j, n in enumerate(sens.parameters.names) if n.startswith("points.")]
    d = np.nan_to_num(np.abs(sens.derivative[0][:, points]))
    return {c for k, c in enumerate(sens.columns) if np.all(d[k] <= FIXED_TOLERANCE)}
