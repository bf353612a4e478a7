"""``[suspension] kind = "hydropneumatic"`` in any vehicle file: the design chain's
four mode rates (springs or struts), the struts inside the Ghike & Shim 14-DOF
model, and the file checks."""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path

import numpy as np
import pytest

from suspkit.dynamics.integrate import rhs_single, simulate
from suspkit.dynamics.maneuvers import build_maneuver
from suspkit.dynamics.model import ModelOptions, static_state
from suspkit.dynamics.params import pack
from suspkit.dynamics.vehicle_params import params_from_vehicle
from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle, vehicle_from_dict
from suspkit.vehicle_design import design
from tests.cli_run import run_cli

ROOT = Path(__file__).parents[1] / "hardpoints"
SPRINGS = load_vehicle(ROOT / "ghike_shim.toml")
STRUTS = load_vehicle(ROOT / "ghike_shim_hydro.toml")
MODES = ("bounce_stiffness_N_per_m", "roll_stiffness_Nm_per_rad", "pitch_stiffness_Nm_per_rad",
         "warp_stiffness_N_per_m")


def configured(name: str):
    s = STRUTS.suspension
    return dataclasses.replace(STRUTS, suspension=dataclasses.replace(
        s, settings=dataclasses.replace(s.settings, configuration=name)))


def modes(vehicle) -> dict[str, float]:
    v = design(vehicle).vehicle
    return {k: v[f"mode_{k}"].value for k in MODES}


def test_spring_mode_rates_closed_form():
    """Springs: bounce = 2 (k_f + k_r), roll = (c/2)^2 sum k, pitch = 2 (a^2 k_f + b^2 k_r),
    warp = bounce (no bars on the appendix car)."""
    m = modes(SPRINGS)
    kf, kr, a, b, half = 35000.0, 30000.0, 1.016, 1.524, 0.75
    assert m["bounce_stiffness_N_per_m"] == pytest.approx(2 * (kf + kr))
    assert m["roll_stiffness_Nm_per_rad"] == pytest.approx(half ** 2 * 2 * (kf + kr))
    assert m["pitch_stiffness_Nm_per_rad"] == pytest.approx(2 * (a * a * kf + b * b * kr))
    assert m["warp_stiffness_N_per_m"] == pytest.approx(2 * (kf + kr))
    damping = design(SPRINGS).vehicle["mode_bounce_damping_N_s_per_m"].value
    assert damping == pytest.approx(2 * (2500.0 + 2000.0))


def test_strut_wheel_rates_closed_form():
    """U1 struts: wheel rate n (p0 + p_amb) A_r^2 / V with p0 = F / A_r (motion ratio 1);
    the chain's axle roll rates add up to the circuit's roll mode."""
    r = design(configured("U1"))
    strut = STRUTS.suspension.front_strut
    load = 1440.0 * 9.81 * 1.524 / 2.54 / 2
    expected = 1.4 * (load / strut.rod_area_m2 + 101325.0) * strut.rod_area_m2 ** 2 / 2.1e-4
    assert r.front["wheel_rate_N_per_m"].value == pytest.approx(expected, rel=1e-9)
    assert r.front["wheel_rate_N_per_m"].source == "struts"
    total = (r.front["roll_stiffness_springs_Nm_per_rad"].value
             + r.rear["roll_stiffness_springs_Nm_per_rad"].value)
    assert total == pytest.approx(r.vehicle["mode_roll_stiffness_Nm_per_rad"].value)


def test_x_coupling_keeps_bounce_and_warp_and_stiffens_roll_and_pitch():
    """Seed 004's claim on another car: X coupling leaves bounce and warp (the spec's
    identity holds with the ambient pressure too: every row of B sums to A_r) and
    stiffens roll and pitch; U1bar matches C1 in roll and U1 in pitch."""
    u1, c1, bar = modes(configured("U1")), modes(configured("C1")), modes(configured("U1bar"))
    for key in ("bounce_stiffness_N_per_m", "warp_stiffness_N_per_m"):
        assert c1[key] == pytest.approx(u1[key], rel=1e-9)
    assert c1["roll_stiffness_Nm_per_rad"] > 4.0 * u1["roll_stiffness_Nm_per_rad"]
    assert c1["pitch_stiffness_Nm_per_rad"] > 4.0 * u1["pitch_stiffness_Nm_per_rad"]
    assert bar["roll_stiffness_Nm_per_rad"] == pytest.approx(c1["roll_stiffness_Nm_per_rad"])
    assert bar["pitch_stiffness_Nm_per_rad"] == pytest.approx(u1["pitch_stiffness_Nm_per_rad"])


def test_struts_in_the_14dof_model():
    """The Ghike & Shim model on U1 struts: at rest an equilibrium; a small step steer
    rolls as the same car on springs of the struts' linearised rates (within 5 %, the
    gas springs' nonlinearity); C1 rolls far less."""
    u1 = params_from_vehicle(configured("U1"))
    row = pack(u1)[0]
    m = build_maneuver("straight", u1.steering_ratio, speed_kmh=50.0)
    arrays = (ModelOptions().vector(), m.schedule_t, m.schedule, m.controller(), m.path,
              m.road, np.zeros((2, 4, 2)))
    dx = rhs_single(0.0, static_state(row, m.speed_m_s, 0.0), row, *arrays)
    dx[9] = 0.0                                       # dX/dt = u
    assert np.abs(dx).max() < 1e-9
    springs = params_from_vehicle(SPRINGS).with_values(
        front={"wheel_rate_N_per_m": u1.front.wheel_rate_N_per_m},
        rear={"wheel_rate_N_per_m": u1.rear.wheel_rate_N_per_m})
    step = build_maneuver("step_steer", 20.0, speed_kmh=80.0, steer_deg=0.5)
    roll_u1 = simulate(u1, step).steady("roll_deg")
    assert roll_u1 == pytest.approx(simulate(springs, step).steady("roll_deg"), rel=0.05)
    roll_c1 = simulate(params_from_vehicle(configured("C1")), step).steady("roll_deg")
    assert abs(roll_c1) < 0.4 * abs(roll_u1)


@pytest.mark.parametrize("edit, message", [
    (lambda d: d["front"].update(wheel_rate_N_per_m=1.0), "front.wheel_rate_N_per_m"),
    (lambda d: d.pop("suspension"), "circuit"),
    (lambda d: d["suspension"].update(kind="air"), "suspension.kind"),
    (lambda d: d.pop("circuit"), "circuit"),
    (lambda d: d["circuit"]["front_strut"].update(rod_m=0.06), "circuit.front_strut"),
    (lambda d: d["circuit"].update(configuration="X9"), "circuit.configuration"),
])
def test_bad_hydro_suspension_names_the_key(edit, message):
    data = tomllib.loads((ROOT / "ghike_shim_hydro.toml").read_text())
    edit(data)
    with pytest.raises(SuspkitInputError, match=message):
        vehicle_from_dict(data, source="car.toml")


def test_design_command_prints_the_mode_rates(capsys, monkeypatch):
    from suspkit.fields import field

    monkeypatch.setenv("COLUMNS", "200")          # labels on one line in the table
    for path in ("ghike_shim.toml", "ghike_shim_hydro.toml"):
        result = run_cli(capsys, "design", ROOT / path)
        assert result.code == 0, result.output
        for key in MODES:
            assert f"│ {field(f'mode_{key}').label} " in result.stdout
