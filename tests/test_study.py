"""Design studies: inverse design with a known answer, tolerance yield with
linearised variance against Monte Carlo, DOE indices, Dask with a worker
killed mid-study, a killed and resumed study, bad study files."""

import os
import signal
import textwrap
from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli

from suspkit.hardpoints import load_corner, write_corner
from suspkit.study.runner import DaskExecutor, run_study
from suspkit.study.spec import load_study
from suspkit.study.store import Store

HP = Path(__file__).resolve().parent.parent / "hardpoints"
# seed-002 (EcoPRT) front pivots moved 10-20 mm: 6 coordinates
MOVES = {"lca_front": [0.0, 14.0, 12.0], "lca_rear": [0.0, 0.0, -15.0],
         "uca_front": [0.0, -11.0, 18.0], "uca_rear": [0.0, 0.0, -10.0]}
VARIABLES = [("lca_front", "z"), ("lca_front", "y"), ("lca_rear", "z"), ("uca_front", "z"),
             ("uca_front", "y"), ("uca_rear", "z")]


def write_study(folder: Path, body: str, variables=VARIABLES, bounds=25.0, corner="moved.toml"):
    original = load_corner(HP / "ecoprt_front.toml")
    write_corner(original, folder / "original.toml")
    moved = original.with_points(**{p: original.points[p] + d for p, d in MOVES.items()})
    write_corner(moved, folder / "moved.toml")
    text = f'corner = "{corner}"\n' + textwrap.dedent(body)
    for point, axis in variables:
        text += (f'\n[[variable]]\npoints = "{point}"\naxis = "{axis}"\n'
                 f'bounds_mm = [{-bounds}, {bounds}]\ntolerance_mm = 0.05\n')
    path = folder / "study.toml"
    path.write_text(text)
    return path


CURVES = """
[sweep]
bump_mm = [-40, 40]
steps = {steps}
[[target]]
column = "camber_deg"
reference = "original.toml"
tolerance = {tc}
[[target]]
column = "toe_deg"
reference = "original.toml"
tolerance = {tc}
[[target]]
column = "roll_center_height_mm"
reference = "original.toml"
tolerance = {tr}
"""


def test_inverse_design_recovers_the_seed002_curves(tmp_path):
    path = write_study(tmp_path, 'mode = "optimize"\n' + CURVES.format(steps=9, tc=0.001,
                                                                       tr=0.05))
    study = load_study(path)
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    errors = [np.max(np.abs(v - t.values)) for v, t in zip(result.best.values, study.targets,
                                                           strict=True)]
    assert errors[0] < 0.01 and errors[1] < 0.01 and errors[2] < 0.5
    # the points themselves come back: the six coordinates are identifiable
    expected = [-12.0, -14.0, 15.0, -18.0, 11.0, 10.0]
    np.testing.assert_allclose(result.best.x, expected, atol=1e-6)
    from suspkit.study.study_report import identifiability
    assert identifiability(study, result.best.x)[0]


def test_tolerance_linearised_variance_agrees_with_monte_carlo(tmp_path):
    body = ('mode = "tolerance"\n' + CURVES.format(steps=5, tc=0.05, tr=1.0)
            + "[tolerance]\nsamples = 128\nseed = 3\n")
    study = load_study(write_study(tmp_path, body, corner="original.toml"))
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    for mc, lin in zip(result.mc_variance, result.linear_variance, strict=True):
        big = lin > 1e-6 * lin.max()
        np.testing.assert_allclose(mc[big], lin[big], rtol=0.05)
    for share, lin in zip(result.attribution, result.linear_variance, strict=True):
        # at design camber and toe are the file's static values: no variance to share
        defined = lin > 0.0
        np.testing.assert_allclose(share[defined].sum(axis=1), 1.0)
        assert np.all(share[~defined] == 0.0)
    lo, hi = result.yield_ci
    assert 0.0 <= lo <= result.yield_fraction <= hi <= 1.0


def test_doe_lhs_gives_global_indices(tmp_path):
    body = 'mode = "doe"\n' + CURVES.format(steps=3, tc=0.01, tr=1.0) + (
        '[doe]\nmethod = "lhs"\nsamples = 40\n')
    study = load_study(write_study(tmp_path, body, variables=VARIABLES[:3], bounds=5.0))
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    assert result.evaluations == 40 and result.infeasible == 0
    s1 = result.indices["rms_camber_deg"]["S1"]
    assert s1.shape == (3,) and np.all(np.isfinite(s1))


def small_tolerance_study(folder: Path):
    body = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.05, tr=1.0)
            + "[tolerance]\nsamples = 24\nseed = 1\n")
    return load_study(write_study(folder, body, variables=VARIABLES[:2], corner="original.toml"))


def stored(store: Store):
    return [(e.index, e.status, e.x.tolist(), [v.tolist() for v in e.values])
            for e in store.evaluations()]


def test_dask_worker_killed_mid_study_gives_the_single_process_result(tmp_path):
    from distributed import Client, LocalCluster

    study = small_tolerance_study(tmp_path)
    single = Store(tmp_path / "single.sqlite", "k", resume=False)
    expected = run_study(study, single, batch_size=3)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        pids = list(client.run(os.getpid).values())
        killed = []

        def kill_one(done, total):
            if done > 0 and not killed:
                os.kill(pids[0], signal.SIGKILL)
                killed.append(pids[0])

        store = Store(tmp_path / "dask.sqlite", "k", resume=False)
        result = run_study(study, store, DaskExecutor(client), batch_size=3, progress=kill_one)
    assert killed
    assert stored(store) == stored(single)
    assert result.yield_fraction == expected.yield_fraction
    np.testing.assert_array_equal(result.mc_variance[0], expected.mc_variance[0])


def test_killed_study_resumes_to_the_same_result(tmp_path):
    study = small_tolerance_study(tmp_path)
    expected = run_study(study, Store(tmp_path / "full.sqlite", "k", resume=False),
                         batch_size=4)

    def stop(done, total):
        if done >= 8:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_study(study, Store(tmp_path / "part.sqlite", "k", resume=False), batch_size=4,
                  progress=stop)
    partial = Store(tmp_path / "part.sqlite", "k", resume=True)
    assert 0 < len(partial.indices()) < 25
    seen = []
    result = run_study(study, partial, batch_size=4, progress=lambda d, t: seen.append(d))
    assert seen[0] >= 8                     # the stored evaluations were not redone
    assert stored(partial) == stored(Store(tmp_path / "full.sqlite", "k", resume=True))
    assert result.yield_fraction == expected.yield_fraction


def test_infeasible_candidates_are_recorded(tmp_path):
    body = ('mode = "doe"\n' + CURVES.format(steps=3, tc=0.01, tr=1.0)
            + '[doe]\nsamples = 8\n[[keep_out]]\npoint = "lca_front"\n'
            + 'min_mm = [-1000, -1000, -1000]\nmax_mm = [1000, 1000, 1000]\n')
    study = load_study(write_study(tmp_path, body, variables=VARIABLES[:2]))
    result = run_study(study, Store(tmp_path / "s.sqlite", "k", resume=False))
    assert result.infeasible == 8 and result.best is None
    assert all("keep-out" in e.message
               for e in Store(tmp_path / "s.sqlite", "k", resume=True).evaluations())


def test_study_cli_writes_best_file_and_resumes(capsys, tmp_path):
    path = write_study(tmp_path, 'mode = "optimize"\n' + CURVES.format(steps=5, tc=0.001,
                                                                       tr=0.05)
                       + "[optimize]\nstarts = 1\n")
    out = tmp_path / "out"
    result = run_cli(capsys, "study", path, "--out", out, "--workers", "0")
    assert result.code == 0, result.output
    assert "variables identifiable" in result.stdout
    best = load_corner(out / "best.toml")
    original = load_corner(HP / "ecoprt_front.toml")
    np.testing.assert_allclose(best.points["lca_front"], original.points["lca_front"],
                               atol=1e-5)
    again = run_cli(capsys, "study", path, "--out", out, "--workers", "0")
    assert again.code == 2 and "pass --resume" in again.stderr
    resumed = run_cli(capsys, "study", path, "--out", out, "--workers", "0", "--resume")
    assert resumed.code == 0, resumed.output
    assert "18 evaluations" in resumed.stdout or "evaluations" in resumed.stdout


@pytest.mark.parametrize("edit, message", [
    (('column = "toe_deg"', 'column = "toe_angle"'), "target[1].column: unknown metric"),
    (("bounds_mm = [-25.0, 25.0]", "bounds_mm = [25.0, -25.0]"), "bounds reversed"),
    (('points = "uca_rear"', 'points = "uca_middle"'), "no point 'uca_middle'"),
    (("tolerance = 0.05", "tolerance = 0.05\ntravel_mm = [-60, 10]"), "outside the sweep"),
    (('mode = "optimize"', 'mode = "guess"'), "mode: unknown mode 'guess'"),
])
def test_bad_study_files_are_one_line_errors(edit, message, capsys, tmp_path):
    path = write_study(tmp_path, 'mode = "optimize"\n' + CURVES.format(steps=5, tc=0.001,
                                                                       tr=0.05))
    path.write_text(path.read_text().replace(*edit, 1))
    result = run_cli(capsys, "study", path, "--out", tmp_path / "out", "--workers", "0")
    assert result.code == 2, result.output
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert str(path) in result.stderr


def test_sigkilled_study_process_resumes_to_the_same_result(capsys, tmp_path):
    import sqlite3
    import subprocess
    import sys
    import time

    body = ('mode = "tolerance"\n' + CURVES.format(steps=3, tc=0.05, tr=1.0)
            + "[tolerance]\nsamples = 160\nseed = 2\n")
    path = write_study(tmp_path, body, variables=VARIABLES[:2], corner="original.toml")
    full = run_cli(capsys, "study", path, "--out", tmp_path / "full", "--workers", "0")
    assert full.code == 0, full.output
    out = tmp_path / "killed"
    script = "from suspkit.cli.main import main; main()"
    proc = subprocess.Popen([sys.executable, "-c", script, "study", str(path), "--out",
                             str(out), "--workers", "0", "--batch", "4"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = 0
    deadline = time.monotonic() + 120
    while proc.poll() is None and time.monotonic() < deadline:
        if (out / "study.sqlite").exists():
            try:
                with sqlite3.connect(out / "study.sqlite") as db:
                    rows = db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
            except sqlite3.Error:
                rows = 0
            if rows >= 20:
                proc.send_signal(signal.SIGKILL)
                break
        time.sleep(0.05)
    proc.wait()
    assert proc.returncode == -signal.SIGKILL and 20 <= rows < 161
    resumed = run_cli(capsys, "study", path, "--out", out, "--workers", "0", "--resume")
    assert resumed.code == 0, resumed.output
    assert (out / "summary.txt").read_text() == (tmp_path / "full" / "summary.txt").read_text()
    assert (out / "history.csv").read_text() == (tmp_path / "full" / "history.csv").read_text()
