"""The field registry: every quantity a view shows is registered once, with
the unit its name carries; the views of a design are its dataclasses."""

import dataclasses

import pytest

import suspkit as sk
from suspkit import fields
from suspkit.design import results
from suspkit.units import unit_of

SECTIONS = [results.AxleSprings, results.AxleTransfer, results.Roll, results.Cornering,
            results.Rollover, results.Understeer, results.AntiGeometry, results.SizedAxle,
            results.SizingTargets, sk.DesignPoint]


@pytest.mark.parametrize("section", SECTIONS, ids=lambda c: c.__name__)
def test_every_shown_field_is_registered_with_its_suffix_unit(section):
    for f in dataclasses.fields(section):
        if not f.metadata.get("view", True):
            continue
        entry = fields.REGISTRY[f.name]
        assert entry.label and entry.unit == unit_of(f.name), f.name


def test_the_views_name_only_registered_fields():
    from suspkit.cli.validate_cmd import AXLE_ROWS, DESIGN_ROWS
    from suspkit.report import (
        AXLE_PANEL_GROUPS,
        DESIGN_POINT_ROWS,
        PANEL_GROUPS,
        STATIC_QUANTITIES,
    )
    from suspkit.web.app import PLOT_COLUMNS, READOUT_ROWS

    names = [*DESIGN_ROWS, *AXLE_ROWS, *DESIGN_POINT_ROWS, *PLOT_COLUMNS,
             *(k for k, _ in READOUT_ROWS), *(q.name for q in STATIC_QUANTITIES),
             *(q.name for groups in (PANEL_GROUPS, AXLE_PANEL_GROUPS) for _, group in groups
               for q in group)]
    assert [n for n in names if n not in fields.REGISTRY] == []


def test_a_name_is_registered_once():
    fields.register("camber_deg", "camber", "deg", "- = top in", "", 3)   # the same: fine
    with pytest.raises(ValueError, match="registered twice"):
        fields.register("camber_deg", "wheel camber")


@pytest.mark.parametrize("path", ["hardpoints/ecoprt.toml", "hardpoints/ghike_shim.toml"])
def test_design_json_is_the_dataclass_view(path):
    d = sk.design(sk.load_vehicle(path))
    data = d.to_json()
    for name, axle in (("front", d.front), ("rear", d.rear)):
        for key, quantity in axle.quantities().items():
            assert data[name]["sources"][key] == quantity.source
            assert data[name][key] == fields.plain(quantity.value)
            assert key in fields.REGISTRY
    vehicle_keys = set(data["vehicle"]) - {"sources", "notes"}
    assert vehicle_keys == set(d.vehicle.quantities()) <= set(fields.REGISTRY)
    assert data["vehicle"]["notes"] == list(d.notes)
    # typed access and the view agree
    gradient = d.vehicle.roll.roll_gradient_deg_per_g
    assert data["vehicle"]["roll_gradient_deg_per_g"] == gradient.value


def test_dynamics_namespace_exports_the_road_from_a_vehicle():
    from suspkit.dynamics import kinematics_tables, params_from_design, params_from_vehicle
    from suspkit.simulation import Simulation

    assert Simulation is sk.Simulation          # the one simulation over every model
    assert callable(params_from_vehicle) and callable(params_from_design)
    assert callable(kinematics_tables)
