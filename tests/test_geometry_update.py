"""In-place geometry update of a Linkage (study candidates): for corners of
the same structure with hardpoints moved, a linkage updated in place solves
bit for bit like a freshly built one; other structures are refused."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import load_corner
from suspkit.linkage import Linkage

HP = Path(__file__).resolve().parent.parent / "hardpoints"
FILES = ["ecoprt_front.toml", "macpherson_hatchback.toml", "pushrod_fsae.toml",
         "pullrod_fsae.toml", "sla_upper_spring.toml"]
CORNERS = {name: load_corner(HP / name) for name in FILES}
LINKAGES = {name: Linkage(corner) for name, corner in CORNERS.items()}
TRAVEL = np.linspace(-25.0, 25.0, 11)


def _moved(corner, picks, offsets):
    names = sorted(corner.points)
    moves = {}
    for pick, offset in zip(picks, offsets, strict=True):
        name = names[pick % len(names)]
        moves[name] = moves.get(name, corner.points[name]) + np.asarray(offset)
    return corner.with_points(**moves)


def _assert_same(a, b):
    for field in ("points_mm", "velocity_per_travel", "velocity_per_rack"):
        da, db = getattr(a, field), getattr(b, field)
        assert da.keys() == db.keys()
        for key in da:
            assert np.array_equal(da[key], db[key]), (field, key)
    assert np.array_equal(a.residual_mm, b.residual_mm)
    assert np.array_equal(a.iterations, b.iterations)


offset = st.lists(st.floats(-4.0, 4.0, allow_nan=False), min_size=3, max_size=3)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(FILES), picks=st.lists(st.integers(0, 99), min_size=1, max_size=4),
       data=st.data())
def test_update_equals_fresh_build(name, picks, data):
    offsets = data.draw(st.lists(offset, min_size=len(picks), max_size=len(picks)))
    try:
        corner = _moved(CORNERS[name], picks, offsets)
        fresh = Linkage(corner)
    except SuspkitInputError:
        return                       # a perturbation that cannot assemble: nothing to compare
    linkage = LINKAGES[name]
    linkage.update_geometry(corner)
    rack = 0.0 if not corner.steered else np.linspace(-5.0, 5.0, len(TRAVEL))
    _assert_same(linkage.solve_path(TRAVEL, rack), fresh.solve_path(TRAVEL, rack))
    linkage.update_geometry(CORNERS[name])      # and back: the original again, exactly
    _assert_same(linkage.solve_path(TRAVEL), Linkage(CORNERS[name]).solve_path(TRAVEL))


def test_update_mirrored_side_and_other_type_are_refused():
    linkage = Linkage(CORNERS["ecoprt_front.toml"])
    with pytest.raises(ValueError, match="not the same linkage structure"):
        linkage.update_geometry(CORNERS["macpherson_hatchback.toml"])
    with pytest.raises(ValueError, match="not the same linkage structure"):
        linkage.update_geometry(CORNERS["ecoprt_front.toml"].mirrored())


def test_update_to_unassemblable_corner_raises_and_recovers():
    corner = CORNERS["pushrod_fsae.toml"]
    p = corner.points
    axis = p["rocker_axis"] - p["rocker_pivot"]
    axis = axis / np.linalg.norm(axis)
    radial = p["rod_inner"] - p["rocker_pivot"]
    radial -= (radial @ axis) * axis
    # the rod along the rocker's radius: rocker on dead center (as in test_solver)
    broken = corner.with_points(rod_outer=p["rod_inner"] + 1.5 * radial)
    linkage = Linkage(corner)
    with pytest.raises(SuspkitInputError, match="cannot assemble at design"):
        linkage.update_geometry(broken)
    linkage.update_geometry(corner)
    _assert_same(linkage.solve_path(TRAVEL), Linkage(corner).solve_path(TRAVEL))


def test_axle_update_equals_fresh_axle_on_the_outward_bump():
    from suspkit.linkage import Axle

    base = CORNERS["ecoprt_front.toml"]
    moved = _moved(base, [3, 7], [[2.0, -1.5, 3.0], [-2.5, 1.0, 0.5]])
    axle = Axle(base)
    axle.solve(np.linspace(-50.0, 50.0, 21))
    axle.update_geometry(moved)
    travel = np.linspace(-50.0, 50.0, 21)
    _assert_same(axle.solve(travel).left, Axle(moved).solve(travel).left)
