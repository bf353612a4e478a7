"""Real-time factors of the 14-DOF model, and of CommonRoad's multi-body model as a peer;
and of the 6-DOF heavy-vehicle model (seed 003, M1 and M2).

    python bench/dynamics.py [--batch 1000] [--dt-ms 10] [--only 14dof|heavy]

Heavy vehicle: seed 003's slalom (4 cones 40 m apart, open-loop sine steer, 2 deg at the
road wheel, speed held) at 60 km/h, 10.7 s, of hardpoints/heavy_truck.toml; single run
with ``solve_ivp`` (RK45, events) and with the compiled fixed-step RK4 (``--heavy-dt-ms``,
its largest difference from RK45 in roll and tire load), and a batch of N variants
(sprung mass +-20 %) on both cores.

Last, the hydro-pneumatic truck of seed 004 (``bench/hydropneumatic.py rtf``: braking
in a turn with LSODA, ride with the compiled RK4 at 1 ms, single and a batch of up to
200 variants).

One input for all: a 10 s ISO 3888-1 double lane change at 80 km/h (pure-pursuit
driver, speed held) of the seed-000 appendix car.

1. suspkit single run, scipy ``solve_ivp`` (LSODA with the compiled Jacobian, rtol 1e-6,
   events): the ``simulate`` path, defaults unchanged;
2. suspkit single run, compiled fixed step (exponential RK4, ``--dt-ms``), and its
   difference from a 0.25 ms reference in roll, lateral acceleration and tire loads;
3. suspkit batch of N parameter variants (front wheel rate +-30 %), same step, both
   cores; aggregate = N x 10 s / wall time, and per CPU-second (what the cores did
   when the machine is shared);
4. the peer: ``vehicle_dynamics_mb`` of commonroad-vehicle-models (29 states, pure
   Python), its own BMW 320i parameter set (parameters_vehicle2), driven by the
   road-wheel steer history of our run (as its steering-rate input), integrated with
   scipy ``odeint`` (what CommonRoad's own tests use) and ``solve_ivp`` RK45. Its batch
   figure is its single-run rate times the cores, the best a pure-Python model can do.

Real-time factor = simulated seconds / wall seconds. Compilation is excluded (warm-up
run first); numba caches it on disk anyway. Best of 3 for the single runs.
"""

from __future__ import annotations

import argparse
import os

import numpy as np
from timing import best_of

from suspkit.dynamics.integrate import simulate, simulate_batch
from suspkit.dynamics.maneuvers import build_maneuver
from suspkit.dynamics.params import ghike_shim_appendix

DURATION_S = 10.0
REFERENCE_DT_S = 2.5e-4
COMPARED = ("roll_deg", "ay_g", "fz_fl_N", "fz_fr_N", "fz_rl_N", "fz_rr_N")


def _max_diff(run, ref) -> dict:
    """Largest difference of each compared signal, ``run`` and ``ref`` on one time grid."""
    return {name: float(np.nanmax(np.abs(run.signal(name)[0] - ref.signal(name)[0])))
            for name in COMPARED}


def ours(n_batch: int, dt_s: float) -> tuple[dict, dict, np.ndarray, np.ndarray]:
    car = ghike_shim_appendix()
    man = build_maneuver("double_lane_change", car.steering_ratio, speed_kmh=80.0,
                         duration_s=DURATION_S)
    result = simulate(car, man)                                 # warm-up / compile
    simulate_batch(car, man, dt_s=dt_s)
    rates = car.front.wheel_rate_N_per_m * np.linspace(0.7, 1.3, n_batch)
    batch_car = car.with_values(front={"wheel_rate_N_per_m": rates})
    single_ivp, _ = best_of(lambda: simulate(car, man))
    single_fixed, _ = best_of(lambda: simulate_batch(car, man, dt_s=dt_s))
    batch_wall, batch_cpu = best_of(
        lambda: simulate_batch(batch_car, man, dt_s=dt_s, output_dt_s=0.05), repeat=1)
    rates_out = {
        "single solve_ivp LSODA": DURATION_S / single_ivp,
        f"single fixed step {dt_s * 1e3:g} ms": DURATION_S / single_fixed,
        f"batch {n_batch} fixed step, aggregate": n_batch * DURATION_S / batch_wall,
        f"batch {n_batch}, per CPU-second": n_batch * DURATION_S / batch_cpu,
    }
    fixed = simulate_batch(car, man, dt_s=dt_s)
    reference = simulate_batch(car, man, dt_s=REFERENCE_DT_S)
    y_err = np.max(np.abs(result["y_m"] - np.interp(result["x_m"], man.path[:, 0],
                                                    man.path[:, 1])))
    accuracy = {f"fixed {dt_s * 1e3:g} ms vs {REFERENCE_DT_S * 1e3:g} ms, max |diff| {k}": v
                for k, v in _max_diff(fixed, reference).items()}
    accuracy["fixed vs LSODA, max |diff| roll_deg"] = float(np.max(np.abs(
        fixed.signal("roll_deg")[0] - result["roll_deg"])))
    accuracy["driver: path error max (m)"] = float(y_err)
    return rates_out, accuracy, result["time_s"], np.radians(result["steer_deg"])


def peer(t: np.ndarray, steer_rad: np.ndarray) -> dict:
    try:
        from scipy.integrate import odeint, solve_ivp
        from vehiclemodels.init_mb import init_mb
        from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
        from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb
    except ImportError as err:
        return {"unavailable": f"commonroad-vehicle-models not installed ({err})"}
    p = parameters_vehicle2()
    rate = np.gradient(steer_rad, t)
    x0 = init_mb([0.0, 0.0, 0.0, 80.0 / 3.6, 0.0, 0.0, 0.0], p)

    def f(x, tt):
        return vehicle_dynamics_mb(x, [float(np.interp(tt, t, rate)), 0.0], p)

    grid = np.linspace(0.0, DURATION_S, 1001)
    t_odeint, _ = best_of(lambda: odeint(f, x0, grid), repeat=1)
    t_rk45, _ = best_of(lambda: solve_ivp(lambda tt, x: f(x, tt), (0.0, DURATION_S), x0,
                                         method="RK45", t_eval=grid), repeat=1)
    cores = os.cpu_count() or 1
    best = DURATION_S / min(t_odeint, t_rk45)
    return {"single odeint": DURATION_S / t_odeint, "single solve_ivp RK45": DURATION_S / t_rk45,
            f"batch (best single x {cores} cores)": best * cores}


def heavy(n_batch: int, dt_s: float) -> dict:
    """Real-time factors and fixed-step accuracy of the heavy-vehicle model, M1 and M2."""
    from dataclasses import replace

    from suspkit.dynamics.maneuvers import Steering, sine_slalom
    from suspkit.heavy.params import heavy_params_from_vehicle
    from suspkit.heavy.simulate import HeavyOptions, simulate_heavy, simulate_heavy_batch
    from suspkit.vehicle import load_vehicle

    truck = heavy_params_from_vehicle(load_vehicle("hardpoints/heavy_truck.toml"))
    man = sine_slalom(Steering(truck.steering_ratio), speed_kmh=60.0, steer_deg=2.0)
    variants = [replace(truck, sprung_mass_kg=m)
                for m in truck.sprung_mass_kg * np.linspace(0.8, 1.2, n_batch)]
    out = {}
    for form in ("M1", "M2"):
        opts = HeavyOptions(form=form)
        result = simulate_heavy(truck, man, opts)                    # warm-up / compile
        fixed = simulate_heavy_batch([truck], man, opts, dt_s=dt_s)
        single_ivp, _ = best_of(lambda opts=opts: simulate_heavy(truck, man, opts))
        single_fixed, _ = best_of(
            lambda opts=opts: simulate_heavy_batch([truck], man, opts, dt_s=dt_s))
        batch_wall, batch_cpu = best_of(lambda opts=opts: simulate_heavy_batch(
            variants, man, opts, dt_s=dt_s, output_dt_s=0.05), repeat=1)
        out[f"{form} single solve_ivp RK45"] = man.duration_s / single_ivp
        out[f"{form} single fixed step {dt_s * 1e3:g} ms"] = man.duration_s / single_fixed
        out[f"{form} batch {n_batch}, aggregate"] = n_batch * man.duration_s / batch_wall
        out[f"{form} batch {n_batch}, per CPU-second"] = n_batch * man.duration_s / batch_cpu
        n = min(result["time_s"].size, fixed.time_s.size)
        out[f"{form} fixed vs RK45, max |diff| roll_deg"] = float(np.max(np.abs(
            fixed.signal("roll_deg")[0, :n] - result["roll_deg"][:n])))
        out[f"{form} fixed vs RK45, max |diff| fz_rr_N"] = float(np.max(np.abs(
            fixed.signal("fz_rr_N")[0, :n] - result["fz_rr_N"][:n])))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=1000)
    parser.add_argument("--dt-ms", type=float, default=10.0,
                        help="fixed step of the compiled runs (ms)")
    parser.add_argument("--heavy-dt-ms", type=float, default=10.0,
                        help="fixed step of the heavy-vehicle model's compiled runs (ms)")
    parser.add_argument("--only", choices=("14dof", "heavy"), default=None)
    args = parser.parse_args()
    load_before = os.getloadavg()[0]
    if args.only != "14dof":
        print(f"6-DOF heavy vehicle (seed 003), slalom 60 km/h, {os.cpu_count()} cores")
        for key, value in heavy(args.batch, args.heavy_dt_ms * 1e-3).items():
            unit = "x real time" if "single" in key or "batch" in key else ""
            print(f"  {key:48s} {value:10.4g} {unit}")
        if args.only == "heavy":
            return
    mine, accuracy, t, steer = ours(args.batch, args.dt_ms * 1e-3)
    theirs = peer(t, steer)
    print(f"10 s ISO 3888-1 double lane change, 80 km/h, {os.cpu_count()} cores, "
          f"load average {load_before:.2f} before / {os.getloadavg()[0]:.2f} after")
    print("suspkit 14-DOF (Ghike & Shim)")
    for key, value in mine.items():
        print(f"  {key:44s} {value:10.1f} x real time")
    for key, value in accuracy.items():
        print(f"  {key:62s} {value:10.3g}")
    print("CommonRoad vehicle_dynamics_mb")
    for key, value in theirs.items():
        print(f"  {key:44s} " + (f"{value:10.1f} x real time" if isinstance(value, float)
                                 else value))
    if "single odeint" in theirs:
        peer_single = max(theirs["single odeint"], theirs["single solve_ivp RK45"])
        peer_batch = next(v for k, v in theirs.items() if k.startswith("batch"))
        ivp, fixed, batch = (mine[k] for k in list(mine)[:3])
        print(f"ratio single solve_ivp   suspkit / CommonRoad: {ivp / peer_single:8.1f}")
        print(f"ratio single fixed step  suspkit / CommonRoad: {fixed / peer_single:8.1f}")
        print(f"ratio batch aggregate    suspkit / CommonRoad: {batch / peer_batch:8.1f}")
    print("targets (issue 4): single >= 50x, batch >= 2000x aggregate, faster than the peer")
    from hydropneumatic import rtf as hydro_rtf  # bench/hydropneumatic.py, same folder

    print("hydro-pneumatic 14-DOF truck (seed 004; bench/hydropneumatic.py)")
    for key, value in hydro_rtf(min(args.batch, 200)).items():
        print(f"  {key:44s} {value:10.1f} x real time")


if __name__ == "__main__":
    main()
