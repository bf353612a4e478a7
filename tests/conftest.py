"""Test-wide settings.

Hypothesis: no per-example deadline (a loaded 2-core machine makes timing
meaningless), and under CI (``CI`` set) a fixed seed and no example database, so
that a submission's run is reproducible (the same examples every run, none
replayed from an earlier run's failures); locally the examples stay random.

The user's own configuration cannot reach a test: matplotlib reads its
configuration from a fresh folder of this session (no ``matplotlibrc`` or style
of the user's home), whatever ``HOME`` is.

Tiers: ``python -m pytest`` runs the full suite (the README's command; slow
fuzz and soak runs are marked ``slow`` and deselected); ``python -m pytest -m
fast`` runs the developer tier (calculators, metrics, kernel, closed forms,
file checks: under a minute), the modules listed in :data:`FAST_MODULES`.
"""

import os
import tempfile

import pytest
from hypothesis import settings

os.environ["MPLCONFIGDIR"] = tempfile.mkdtemp(prefix="suspkit-tests-matplotlib-")

settings.register_profile("local", deadline=None)
settings.register_profile("ci", deadline=None, derandomize=True, database=None)
settings.load_profile("ci" if os.environ.get("CI") else "local")

FAST_MODULES = {
    "test_anti", "test_closed_form", "test_design_chain", "test_design_seed002",
    "test_dynamics_rigid_body", "test_dynamics_tire", "test_fields", "test_golden",
    "test_hardpoints", "test_heavy_tire", "test_kernel", "test_kinematics_seed002",
    "test_plausibility", "test_validation", "test_vehicle", "test_cli_commands",
    "test_packaging", "test_solver", "test_axle", "test_templates", "test_conformance",
    "test_reference_natural", "test_axle_reference", "test_axle_main",
}


def pytest_collection_modifyitems(config, items):
    for item in items:
        if item.module.__name__.rpartition(".")[2] in FAST_MODULES:
            item.add_marker(pytest.mark.fast)
