"""Issue 11 item 1: ``simulate`` runs for a user who cannot write where suspkit is
installed; the compiled code is cached in the user's cache folder, or not at all.

The package (suspkit, cli, web laid out as installed) is copied to a temporary
folder made read-only and run through PYTHONPATH by an unprivileged process: the
``nobody`` user where it can reach the interpreter, else root without the
capabilities that bypass file permissions (CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH).
"""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from unprivileged import unprivileged

ROOT = Path(__file__).resolve().parents[1]
VEHICLE = ROOT / "hardpoints" / "ghike_shim.toml"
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


def _simulate(sandbox: Path, *, home_writable: bool):
    prefix, as_nobody = unprivileged(sandbox)
    site = _read_only_install(sandbox)
    home = _world_dir(sandbox / "home", writable=home_writable, owner=as_nobody)
    work = _world_dir(sandbox / "work", writable=True, owner=as_nobody)
    shutil.copy(VEHICLE, work / VEHICLE.name)
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("NUMBA_", "XDG_", "PYTHON"))}
    env.update(HOME=str(home), PYTHONPATH=str(site), PYTHONDONTWRITEBYTECODE="1")
    code = "import sys; from suspkit.cli.main import main; sys.argv[0] = 'suspkit'; main()"
    done = subprocess.run(
        [*prefix, sys.executable, "-c", code, "simulate", VEHICLE.name, "-m", "step-steer",
         "--duration-s", "0.2", "--out", "run"],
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


@pytest.mark.slow
def test_simulate_caches_in_the_user_cache_folder(sandbox):
    """HOME writable: the compiled code lands in ~/.cache/suspkit/numba/<key>."""
    done, home, work = _simulate(sandbox, home_writable=True)
    assert done.returncode == 0, done.stderr
    cached = list((home / ".cache" / "suspkit" / "numba").rglob("*.nbi"))
    assert cached, sorted(str(p) for p in home.rglob("*"))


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
