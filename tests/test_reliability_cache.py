"""Issue 11 item 1: ``simulate`` runs for a user who cannot write where suspkit is
installed; the compiled code is cached in the user's cache folder, or not at all.

The package (suspkit, cli, web laid out as installed) is copied to a temporary
folder made read-only and run through PYTHONPATH by an unprivileged process: the
``nobody`` user where it can reach the interpreter, else root without the
capabilities that bypass file permissions (CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH).
"""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

import pytest
from unprivileged import unprivileged

ROOT = Path(__file__).resolve().parents[1]
VEHICLE = ROOT / "hardpoints" / "ecoprt.toml"      # a vehicle on two corner files
FILES = (VEHICLE, *(ROOT / "hardpoints" / f"ecoprt_{end}.toml" for end in ("front", "rear")))


def _read_only_install(base: Path) -> Path:
    """suspkit/, suspkit/cli/, suspkit/web/ copied under ``base``/site, read-only."""
    site = base / "site"
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(ROOT / "suspkit", site / "suspkit", ignore=ignore)
    shutil.copytree(ROOT / "cli", site / "suspkit" / "cli", ignore=ignore)
    shutil.copytree(ROOT / "web", site / "suspkit" / "web", ignore=ignore)
    for path in [site, *site.rglob("*")]:
        mode = path.stat().st_mode
        path.chmod(mode & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))
    return site


def _world_dir(path: Path, *, writable: bool, owner: bool) -> Path:
    path.mkdir()
    if owner:
        os.chown(path, 65534, 65534)
    path.chmod(0o755 if writable else 0o555)
    return path


@pytest.fixture
def sandbox():
    base = Path(tempfile.mkdtemp(prefix="suspkit-ro-install-"))   # reachable by nobody
    base.chmod(0o755)
    yield base
    for path in [base, *base.rglob("*")]:
        if not path.is_symlink():
            path.chmod(path.stat().st_mode | stat.S_IWUSR)
    shutil.rmtree(base)


def _simulate(sandbox: Path, *, home_writable: bool, out: str = "run"):
    """``suspkit simulate`` (2 s of a step steer) as an unprivileged user from the
    read-only install, its HOME writable or not; (process, home, work folder).
    A second call in the same sandbox reuses its install, HOME and work folder
    (``home_writable`` is the first call's), so it sees the first run's cache."""
    prefix, as_nobody = unprivileged(sandbox)
    site = sandbox / "site"
    if not site.exists():
        _read_only_install(sandbox)
    home, work = sandbox / "home", sandbox / "work"
    if not home.exists():
        _world_dir(home, writable=home_writable, owner=as_nobody)
        _world_dir(work, writable=True, owner=as_nobody)
    for path in FILES:
        shutil.copy(path, work / path.name)
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("NUMBA_", "XDG_", "PYTHON"))}
    env.update(HOME=str(home), PYTHONPATH=str(site), PYTHONDONTWRITEBYTECODE="1")
    code = "import sys; from suspkit.cli.main import main; sys.argv[0] = 'suspkit'; main()"
    done = subprocess.run(
        [*prefix, sys.executable, "-c", code, "simulate", VEHICLE.name, "-m", "step-steer",
         "--duration-s", "2", "--out", out],
        cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert not any(site.rglob("*.nbi")), "numba cached beside the read-only sources"
    return done, home, work


def test_simulate_without_any_writable_cache_folder(sandbox):
    """Neither the package nor HOME can be written: it compiles without a cache."""
    done, home, work = _simulate(sandbox, home_writable=False)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    assert (work / "run" / "summary.json").is_file()
    assert not any(home.iterdir())


def test_simulate_caches_in_the_user_cache_folder_and_the_cache_gives_the_same_numbers(sandbox):
    """HOME writable: the compiled code lands in ~/.cache/suspkit/numba/<key>, and a
    second run, which loads it, gives the first run's time series to the last digit
    (LLVM's reassociation flag made freshly compiled and cached code round
    differently; the adaptive integrator carried that to 1e-3 of a tire force).
    The first run compiles only what it runs, once: its vehicle model, one
    specialisation of each function (an argument typed two ways compiles the
    function and its callees twice), and not the kinematics kernel (the design's
    corners need a few dozen states: interpreted)."""
    first, home, work = _simulate(sandbox, home_writable=True, out="first")
    assert first.returncode == 0, first.stderr
    cached = list((home / ".cache" / "suspkit" / "numba").rglob("*.nbi"))
    assert cached, sorted(str(p) for p in home.rglob("*"))
    # an entry's code: <module>.<function>-<line>.py<version>.<specialisation>.nbc
    compiled = Counter(p.name.rsplit(".", 3)[0]
                       for p in (home / ".cache" / "suspkit" / "numba").rglob("*.nbc"))
    assert {name: n for name, n in compiled.items() if n > 1} == {}
    assert not [name for name in compiled if name.startswith("kernel.")], sorted(compiled)
    assert "kinematics" not in first.stderr, first.stderr
    again, _, _ = _simulate(sandbox, home_writable=True, out="again")
    assert again.returncode == 0, again.stderr
    assert "compiling" in first.stderr and "compiling" not in again.stderr
    assert (work / "again" / "timeseries.csv").read_bytes() == \
        (work / "first" / "timeseries.csv").read_bytes()


def test_cache_key_changes_with_any_jitted_module(tmp_path):
    """Editing any module that uses numba moves the cache to a fresh folder (numba
    alone would keep a function compiled with the old version of another file's
    inlined callee); editing other modules does not."""
    from suspkit.jit_cache import sources_key

    (tmp_path / "a.py").write_text("from numba import njit\n")
    (tmp_path / "b.py").write_text("x = 1\n")
    key = sources_key(tmp_path)
    (tmp_path / "b.py").write_text("x = 2\n")
    assert sources_key(tmp_path) == key
    (tmp_path / "a.py").write_text("from numba import njit  # edited\n")
    assert sources_key(tmp_path) != key


def test_cache_folder_follows_the_environment(tmp_path):
    from suspkit.jit_cache import cache_dir

    assert cache_dir({"XDG_CACHE_HOME": str(tmp_path)}).parent == tmp_path / "suspkit" / "numba"
    assert cache_dir({"NUMBA_CACHE_DIR": str(tmp_path / "nb")}).parent == tmp_path / "nb"
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert cache_dir({"NUMBA_CACHE_DIR": str(blocked)}) is None


def test_first_compile_note_once_per_cache_folder(tmp_path, capsys):
    """The note says what is compiled and where it is kept, once; a finished
    compile leaves a marker so that the next process says nothing; a failed
    call leaves none."""
    from suspkit.jit_cache import CompileNote

    with pytest.raises(RuntimeError), CompileNote("the test kernels", 3, tmp_path):
        raise RuntimeError("compile failed")
    assert "compiling the test kernels once (about 3 s; cached in" in capsys.readouterr().err
    note = CompileNote("the test kernels", 3, tmp_path)
    with note:
        pass
    with note:
        pass
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 2 and err[1].startswith("suspkit: the test kernels compiled in ")
    with CompileNote("the test kernels", 3, tmp_path):
        pass
    assert capsys.readouterr().err == ""


def _sweep_fresh(tmp_path: Path, *options: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "SUSPKIT_"))}
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba")
    code = ("import sys; from suspkit.cli.main import main; sys.argv[0] = 'suspkit'; main()")
    return subprocess.run(
        [sys.executable, "-c", code, "sweep", str(ROOT / "hardpoints" / "ecoprt_front.toml"),
         "--format", "csv", "--out", str(tmp_path / "out"), *options],
        env=env, capture_output=True, text=True, timeout=900)


def test_first_sweep_on_an_empty_cache_compiles_nothing(tmp_path):
    """The first run on a fresh install: a 51-state sweep runs the interpreted
    kernel (no compile, nothing cached, no note) and writes the same table as
    the compiled kernel (tests/test_golden.py holds it)."""
    done = _sweep_fresh(tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    assert not (tmp_path / "numba").exists() or not any((tmp_path / "numba").rglob("*.nbi"))


@pytest.mark.slow
def test_first_large_sweep_on_an_empty_cache_says_what_it_compiles(tmp_path):
    """A sweep above the interpreted threshold compiles the kernels: one line
    before (what, about how long, where), one after, cached; the next run says
    nothing."""
    done = _sweep_fresh(tmp_path, "--steps", "401")
    assert done.returncode == 0, done.stderr
    lines = done.stderr.splitlines()
    assert lines[0].startswith("suspkit: compiling the kinematics kernels once (about ")
    assert lines[1].startswith("suspkit: the kinematics kernels compiled in ")
    assert any((tmp_path / "numba").rglob("*.nbi"))
    again = _sweep_fresh(tmp_path, "--steps", "401", "--force")
    assert again.returncode == 0 and again.stderr == "", again.stderr


_SPECIALISATIONS = """
import json, sys
from pathlib import Path
import numpy as np
from suspkit.axle_file import load_axle
from suspkit.cli.main import main
from suspkit.linkage import backend
from suspkit.linkage.dependent import DependentAxle
corner, out, axle = sys.argv[1:4]
sys.argv = ["suspkit", "sweep", corner, "--grid", "--bump", "-40:40", "--steer", "-20:20",
            "--steps", "5", "--format", "csv", "--out", out]
try:
    main()
except SystemExit as done:
    assert not done.code, done.code
travel = np.linspace(-50.0, 50.0, 7)
DependentAxle(load_axle(Path(axle))).solve(travel, -travel)
code = backend.compiled()
print(json.dumps({name: len(getattr(code, name).signatures) for name in backend._functions()}))
"""


def test_first_compile_builds_one_specialisation_of_each_kernel_function(tmp_path):
    """A grid sweep (corner, rack driver) and a dependent axle's solve (two wheel
    drivers) on an empty cache compile each kinematics kernel function, callees
    included, exactly once: an array passed in two layouts (a column view
    ``a[:, c]``, a slice ``work[:, :n]``) or a literal argument compiles a
    function twice."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "SUSPKIT_"))}
    env.update(NUMBA_CACHE_DIR=str(tmp_path / "numba"), SUSPKIT_KERNEL="compiled")
    done = subprocess.run(
        [sys.executable, "-c", _SPECIALISATIONS, str(ROOT / "hardpoints" / "ecoprt_front.toml"),
         str(tmp_path / "out"), str(ROOT / "hardpoints" / "axles" / "watt_sedan_rear.toml")],
        env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    counts = json.loads(done.stdout.splitlines()[-1])
    hot = {"walk", "converge", "evaluate", "forward", "joint_jacobian", "integrate",
           "lu_in_place", "lu_solve_in_place", "_axis_column", "_add_point_rows",
           "_add_point_z_row", "_predict", "body_twists"}
    assert {name for name, n in counts.items() if n == 1} >= hot, counts
    assert {name: n for name, n in counts.items() if n > 1} == {}
