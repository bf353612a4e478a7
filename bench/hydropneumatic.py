"""The hydro-pneumatic truck (seed 004): real-time factors, the docs' figures and the
Table 2 comparison.

    python bench/hydropneumatic.py rtf [--batch 200]   # real-time factors
    python bench/hydropneumatic.py figures             # docs/img/hydro_*.png
    python bench/hydropneumatic.py table2              # markdown table for docs

Real-time factor = simulated seconds / wall seconds, compilation excluded (warm-up
first; numba caches it on disk). Inputs: braking in a turn (5 s, C1) with
``solve_ivp`` LSODA; ride on the smooth road at 70 km/h (10 s, C1) with the compiled
fixed-step RK4 at 1 ms, single and a batch of N variants (sprung mass +-20 %, pressures
re-solved per row) on all cores. Best of 3 for single runs.
"""

from __future__ import annotations

import argparse
import os
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from timing import best_of

from suspkit.dynamics.plots import write_plots
from suspkit.hydropneumatic import maneuvers as hm
from suspkit.hydropneumatic.ride import TABLE2, ride_measures
from suspkit.hydropneumatic.simulate import simulate, simulate_fixed
from suspkit.struts.truck import load_truck

ROOT = Path(__file__).parents[1]
TRUCK = load_truck(ROOT / "hardpoints" / "hydropneumatic_truck.toml")
IMG = ROOT / "docs" / "img"
CONFIGS = ("U1", "U1bar", "C1", "C2", "C3", "C1r")


def rtf(n_batch: int) -> dict:
    """Real-time factors (x real time) of the hydro-pneumatic truck's three paths."""
    brake = hm.braking("braking_in_turn", TRUCK)
    ride = hm.ride(TRUCK, road="smooth", speed_kmh=70.0, duration_s=10.0)
    simulate(TRUCK, brake)
    simulate_fixed(TRUCK, ride)
    variants = [replace(TRUCK, sprung_mass_kg=m)
                for m in TRUCK.sprung_mass_kg * np.linspace(0.8, 1.2, n_batch)]
    single_ivp, _ = best_of(lambda: simulate(TRUCK, brake))
    single_fixed, _ = best_of(lambda: simulate_fixed(TRUCK, ride))
    batch_wall, batch_cpu = best_of(lambda: simulate_fixed(variants, ride, output_dt_s=0.05), 1)
    return {
        "braking in a turn, single solve_ivp LSODA": brake.duration_s / single_ivp,
        "ride, single fixed step RK4 1 ms": ride.duration_s / single_fixed,
        f"ride, batch {n_batch} RK4 1 ms, aggregate": n_batch * ride.duration_s / batch_wall,
        f"ride, batch {n_batch}, per CPU-second": n_batch * ride.duration_s / batch_cpu,
    }


def _compare(runs: dict, signals: tuple, title: str, path: Path) -> None:
    fig = Figure(figsize=(7, 2.6 * len(signals)), dpi=110)
    axes = fig.subplots(len(signals), 1, sharex=True, squeeze=False)[:, 0]
    for ax, (name, label) in zip(axes, signals, strict=True):
        for config, r in runs.items():
            ax.plot(r["time_s"], r[name], label=config, linewidth=1.0)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].set_title(title, fontsize=9)
    axes[0].legend(fontsize=7, ncol=3)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path)


def figures() -> list[Path]:
    """Per manoeuvre a configuration comparison (roll, pitch and their rates); for the
    dry braking in a turn also the plots ``suspkit simulate`` writes (C1); ride: RMS
    acceleration and front-left travel against speed."""
    IMG.mkdir(parents=True, exist_ok=True)
    written = []
    rolling = (("roll_deg", "roll (deg, + left up)"), ("roll_rate_deg_s", "roll rate (deg/s)"),
               ("pitch_deg", "pitch (deg, + nose down)"),
               ("pitch_rate_deg_s", "pitch rate (deg/s)"))
    cases = {"braking_in_turn_dry": lambda t: hm.braking("braking_in_turn", t, mu=0.9),
             "braking_in_turn_wet": lambda t: hm.braking("braking_in_turn", t, mu=0.5,
                                                         decel_g=0.15),
             "split_mu": lambda t: hm.braking("split_mu", t),
             "steady_turn": lambda t: hm.steady_turn(t, speed_m_s=12.0, steer_deg=-4.0)}
    for name, build in cases.items():
        runs = {c: simulate(TRUCK.with_configuration(c), build(TRUCK)) for c in CONFIGS}
        _compare(runs, rolling, f"seed 004 fixture truck: {runs['C1'].meta['description']}",
                 IMG / f"hydro_{name}.png")
        written.append(IMG / f"hydro_{name}.png")
        if name == "braking_in_turn_dry":       # the set suspkit simulate writes, once
            out = IMG / f"hydro_{name}_C1"
            out.mkdir(exist_ok=True)
            written += write_plots(runs["C1"], out)
    speeds = (30, 50, 70, 90, 110)
    fig = Figure(figsize=(7, 6), dpi=110)
    ax_a, ax_t = fig.subplots(2, 1, sharex=True)
    for road, style in (("smooth", "-"), ("medium-rough", "--"), ("rough", ":")):
        rows = {c: [] for c in ("U1", "U1bar", "C1")}
        for v in speeds:
            m = hm.ride(TRUCK, road=road, speed_kmh=v, duration_s=12.0)
            runs = simulate_fixed([TRUCK.with_configuration(c) for c in rows], m)
            for c, r in zip(rows, runs, strict=True):
                rows[c].append(ride_measures(r))
        for c, color in zip(rows, ("C0", "C1", "C2"), strict=True):
            ax_a.plot(speeds, [x.rms_accel_m_s2 for x in rows[c]], style, color=color,
                      label=f"{c} {road}")
            ax_t.plot(speeds, [x.rms_travel_mm[0] for x in rows[c]], style, color=color)
    ax_a.set_ylabel("RMS vertical accel (m/s^2)")
    ax_t.set_ylabel("RMS travel fl (mm)")
    ax_t.set_xlabel("speed (km/h)")
    ax_a.legend(fontsize=6, ncol=3)
    for ax in (ax_a, ax_t):
        ax.grid(True, alpha=0.3)
    ax_a.set_title("ride on ISO 8608 A/B/C roads, 0.3 Hz high-passed (Figs 14-15)", fontsize=9)
    fig.tight_layout()
    fig.savefig(IMG / "hydro_ride.png")
    written.append(IMG / "hydro_ride.png")
    return written


def table2() -> str:
    """Markdown: seed 004's Table 2 against the fixture on the smooth road."""
    lines = ["| measure | " + " | ".join(f"{v} km/h {c} paper / here" for c, v in TABLE2) + " |",
             "|---" * (len(TABLE2) + 1) + "|"]
    got = {}
    for v in (50, 90):
        m = hm.ride(TRUCK, road="smooth", speed_kmh=v, duration_s=12.0)
        runs = simulate_fixed([TRUCK.with_configuration(c) for c in ("C1", "C1r")], m)
        for c, r in zip(("C1", "C1r"), runs, strict=True):
            got[(c, v)] = ride_measures(r)
    rows = [("RMS accel (m/s^2)", lambda x: x.rms_accel_m_s2, "{:.3f}")]
    for k, corner in enumerate(("fl", "fr", "rl", "rr")):
        rows.append((f"RMS travel {corner} (mm)", lambda x, k=k: x.rms_travel_mm[k], "{:.1f}"))
    for k, corner in enumerate(("fl", "fr", "rl", "rr")):
        rows.append((f"peak travel {corner} (mm)", lambda x, k=k: x.peak_travel_mm[k], "{:.1f}"))
    for label, get, fmt in rows:
        cells = [f"{fmt.format(get(TABLE2[key]))} / {fmt.format(get(got[key]))}" for key in TABLE2]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", choices=("rtf", "figures", "table2"))
    parser.add_argument("--batch", type=int, default=200)
    args = parser.parse_args(argv)
    if args.what == "rtf":
        print(f"hydro-pneumatic 14-DOF truck (seed 004), {os.cpu_count()} cores")
        for key, value in rtf(args.batch).items():
            print(f"  {key:48s} {value:10.4g} x real time")
    elif args.what == "figures":
        for path in figures():
            print(path.relative_to(ROOT))
    else:
        print(table2())


if __name__ == "__main__":
    sys.exit(main())
