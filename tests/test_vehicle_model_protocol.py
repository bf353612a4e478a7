"""A fourth vehicle model is one module implementing :class:`suspkit.models.VehicleModel`:
this one, a linear single-track (bicycle) model of a vehicle file, pure Python kernels in
the harness's shape, registered at run time and run through ``sk.Simulation``, the
harness and ``suspkit simulate`` with nothing else changed.

Linear single-track model (ISO: v + left, r + left, steer + left), at the manoeuvre's
speed u: m (dv/dt + u r) = Fyf + Fyr, Iz dr/dt = a Fyf - b Fyr, Fy = C alpha with
alpha_f = delta - (v + a r) / u, alpha_r = -(v - b r) / u (C: both tires of an axle,
N/rad). Steady state: r / delta = u / (L + K u^2), K = m (b / Cf - a / Cr) / L."""

import json
import math
from dataclasses import dataclass

import numpy as np
import pytest

import suspkit as sk
from suspkit import models
from suspkit.dynamics.harness import Events, ModelSetup, run_single
from suspkit.dynamics.results import SimulationResult
from suspkit.dynamics.vehicle_model import LibraryModel, NoBatch, check_options, offered
from suspkit.units import G_M_S2
from tests.cli_run import run_cli

ECOPRT = "hardpoints/ecoprt.toml"
WHEELS = ("fl", "fr", "rl", "rr")
SIGNALS = ("u_m_s", "v_m_s", "yaw_rate_deg_s", "roll_deg", "ax_g", "ay_g", "steer_deg",
           *(f"fz_{c}_N" for c in WHEELS))


def _steer(t, sched_t, sched):
    return float(np.interp(t, sched_t, sched[:, 0]))          # STEER_COL, rad


def _rhs(t, x, p, u, sched_t, sched):
    m, iz, a, b, cf, cr = p[:6]
    delta = _steer(t, sched_t, sched)
    fyf = cf * (delta - (x[0] + a * x[1]) / u)
    fyr = cr * (-(x[0] - b * x[1]) / u)
    return np.array([(fyf + fyr) / m - u * x[1], (a * fyf - b * fyr) / iz])


def _signals(times, states, p, u, sched_t, sched):
    out = np.empty((times.size, len(SIGNALS)))
    for k, (t, x) in enumerate(zip(times, states, strict=True)):
        dv = _rhs(t, x, p, u, sched_t, sched)[0]
        out[k] = (u, x[0], math.degrees(x[1]), 0.0, 0.0, (dv + u * x[1]) / G_M_S2,
                  math.degrees(_steer(t, sched_t, sched)), *p[6:10])
    return out


def _margins(t, x, p, u, sched_t, sched):
    """(lowest static wheel load, its wheel, speed margin): no lift-off, no stop."""
    return float(min(p[6:10])), int(np.argmin(p[6:10])), u


@dataclass(frozen=True)
class BicycleParams:
    """``row``: m kg, Iz kg m^2, a m, b m, Cf N/rad, Cr N/rad, then the four static
    wheel loads N (fl fr rl rr)."""

    name: str
    row: np.ndarray


class Bicycle(NoBatch, LibraryModel):
    name = "bicycle-test"
    description = "linear single-track model (test)"
    options = {}
    takes_design = False
    excluded = {"crosswind": "needs a wind input the single-track model does not have",
                "rough_road": "needs a road input the single-track model does not have"}

    def model_options(self, given=None):
        check_options(self, dict(given or {}), list(self.options))
        return None

    def setup(self, source, options):
        v = getattr(source, "inputs", source)
        length, a = v.wheelbase_m, v.mass.cg_to_front_axle_m
        weight = v.mass.total_kg * G_M_S2
        front, rear = 0.5 * weight * (length - a) / length, 0.5 * weight * a / length
        p = np.array([v.mass.total_kg, v.mass.yaw_inertia_kgm2, a, length - a,
                      2.0 * v.front.tire.cornering_stiffness_N_per_rad,
                      2.0 * v.rear.tire.cornering_stiffness_N_per_rad,
                      front, front, rear, rear])
        return ModelSetup(BicycleParams(v.name, p), notes=["test model"],
                          tire_source="linear")

    def maneuver(self, spec, setup, options):
        return offered(self, spec).build_for(None)

    def run(self, setup, maneuver, options, **solver):
        args = (setup.params.row, maneuver.speed_m_s, maneuver.schedule_t, maneuver.schedule)
        run = run_single(_rhs, _signals, _margins, args, np.zeros(2), maneuver,
                         Events(lift=0, stop=(2,)), WHEELS, method="RK45", rtol=1e-8,
                         atol=1e-10)
        return setup.tag(SimulationResult.from_run(
            run, params=setup.params, maneuver=maneuver, options=options,
            solver="solve_ivp RK45", signal_names=SIGNALS, model={"model": self.name}))

    def state_size(self, setup):
        return 2

    def signal_names(self, setup):
        return SIGNALS


@pytest.fixture
def bicycle():
    model = Bicycle()
    models.register(model)
    yield model
    del models.REGISTRY[model.name]


def _steady_yaw_rate(vehicle, speed_m_s, delta_rad):
    m, _, a, b, cf, cr = Bicycle().setup(vehicle, None).params.row[:6]
    length = a + b
    k = m * (b / cf - a / cr) / length
    return speed_m_s * delta_rad / (length + k * speed_m_s**2)


def test_a_fourth_model_runs_through_the_one_simulation(bicycle):
    assert isinstance(bicycle, models.VehicleModel)
    car = sk.load_vehicle(ECOPRT)
    sim = sk.Simulation(car, sk.maneuvers.step_steer(speed_kmh=30, steer_deg=1.0,
                                                     duration_s=6.0), model="bicycle-test")
    assert sim.model is bicycle
    result = sim.run()
    expected = math.degrees(_steady_yaw_rate(car, 30 / 3.6, math.radians(1.0)))
    assert result.summary()["steady_yaw_rate_deg_s"] == pytest.approx(expected, rel=1e-4)
    assert result.meta["notes"] == ["test model"]
    with pytest.raises(sk.SuspkitInputError, match="wind input"):
        sk.Simulation(car, sk.maneuvers.crosswind(), model=bicycle)


def test_the_command_line_knows_it_by_its_name(bicycle, capsys, tmp_path):
    res = run_cli(capsys, "simulate", ECOPRT, "--model", "bicycle-test", "-m", "step-steer",
                  "--speed-kmh", "30", "--steer-deg", "1", "--out", tmp_path / "o")
    assert res.code == 0, res.output
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["model"] == "bicycle-test"
    bad = run_cli(capsys, "simulate", ECOPRT, "--model", "bicycle-test", "-m", "step-steer",
                  "--variant", "1a", "--out", tmp_path / "b")
    assert bad.code == 2 and "does not apply to model 'bicycle-test'" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1
