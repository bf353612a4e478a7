"""The hypothesis fuzz of ``tests/test_fuzz.py`` extended to ``suspkit study``:
corrupted study files (tree and byte mutations of a small tolerance / doe /
optimize study), corrupted measured-curve tables (CSV), random options, and a
corrupted store resumed.

Every run must: exit 0, 2 or 3 (3: the study ran and says its targets are not
met); never raise; on exit 2 print exactly one line on stderr, ``error: ...``,
and leave no output folder where there was none; on exit 0 / 3 write
``summary.txt`` (no ``nan``) and ``history.csv``. Runs are capped with
``--max-evaluations`` so a legal but large study is refused, not run. The
normal suite runs a few dozen examples; ``-m slow`` runs 1,000 more.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import pytest
from cli_run import run_cli
from hypothesis import given, settings
from hypothesis import strategies as st
from test_fuzz import (
    FUZZ_SETTINGS,
    GARBAGE,
    HARDPOINTS,
    MUTATIONS,
    TEXT_MUTATION,
    _corrupt_toml,
    _files,
    _mutate_text,
    _write,
)

STUDY = '''corner = "corner.toml"
mode = "{mode}"
[sweep]
bump_mm = [-20, 20]
steps = 3
[[variable]]
points = "uca_outer"
axis = "z"
bounds_mm = [-5, 5]
tolerance_mm = 0.5
[[variable]]
points = ["lca_front", "lca_rear"]
rotate = "z"
about = "lca_front"
bounds_deg = [-2, 2]
[[target]]
column = "camber_deg"
travel_mm = [-20, 20]
curve = "camber.csv"
tolerance = 0.05
[[target]]
column = "roll_center_height_mm"
value = 40.0
tolerance = 5.0
[optimize]
starts = 1
[tolerance]
samples = 4
[doe]
samples = 4
'''
CURVE = "travel_mm,camber_deg\n-20,-0.4\n0,0.1\n20,0.9\n"
MAX_EVALUATIONS = "120"


def _check_study(result, args, out: Path, fresh: bool):
    where = f"suspkit {' '.join(map(str, args))}\n{result.output[-2000:]}"
    assert result.code in (0, 2, 3), where
    assert "Traceback" not in result.output, where
    if result.code == 2:
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), where
        if fresh:
            assert not out.exists(), f"{where}\nleft {_files(out)}"
    else:
        summary = (out / "summary.txt").read_text()
        assert "nan" not in summary.lower(), where
        assert (out / "history.csv").read_text().startswith("index,status,cost,"), where


def _study(capsys, folder: Path, *options, fresh: bool = True):
    out = folder / "out"
    args = ["study", folder / "study.toml", "--out", out, "--max-evaluations",
            MAX_EVALUATIONS, *options]
    try:
        result = run_cli(capsys, *args)
    except Exception as err:
        raise AssertionError(f"suspkit {' '.join(map(str, args))} raised "
                             f"{type(err).__name__}: {err}") from err
    _check_study(result, args, out, fresh)
    return result


def _setup(folder: Path, mode: str, study_mutations, curve_mutations) -> None:
    shutil.copy(HARDPOINTS / "ecoprt_front.toml", folder / "corner.toml")
    _write(folder / "study.toml", _corrupt_toml(STUDY.format(mode=mode), study_mutations))
    curve: str | bytes = CURVE
    for mutation in curve_mutations:
        curve = (_mutate_text(curve, mutation) if isinstance(curve, str)
                 else curve[:mutation[1] % (len(curve) + 1)])
    _write(folder / "camber.csv", curve)


def fuzz_study_file(capsys, mode, study_mutations, curve_mutations):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        _setup(folder, mode, study_mutations, curve_mutations)
        _study(capsys, folder)


STUDY_OPTIONS = st.lists(st.tuples(st.sampled_from(["--batch", "--workers",
                                                    "--max-evaluations"]),
                                   st.one_of(GARBAGE, st.sampled_from(["0", "1", "-1", "2.5"]))),
                         min_size=1, max_size=2)


def fuzz_study_options(capsys, mode, options):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        _setup(folder, mode, [], [])
        args = [f"{option}={value}" for option, value in options
                if not (option == "--workers" and value.strip().isdigit()
                        and int(value) > 1)]        # a Dask cluster is not a fuzz case
        _study(capsys, folder, *args)


def fuzz_resumed_store(capsys, mode, store_mutations):
    """A finished study's store corrupted, then resumed: an answer or one line."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        _setup(folder, mode, [], [])
        first = _study(capsys, folder)
        assert first.code in (0, 3), first.output
        store = folder / "out" / "study.sqlite"
        data = store.read_bytes()
        for mutation in store_mutations:
            data = (_mutate_text(data.decode("latin-1"), mutation) if mutation[0] != "deep"
                    else data)
            data = data if isinstance(data, bytes) else data.encode("latin-1")
        store.write_bytes(data)
        _study(capsys, folder, "--resume", fresh=False)


MODES = st.sampled_from(["tolerance", "doe", "optimize"])


@settings(max_examples=30, **FUZZ_SETTINGS)
@given(mode=MODES, study_mutations=MUTATIONS,
       curve_mutations=st.one_of(st.just([]), st.lists(TEXT_MUTATION, min_size=1, max_size=2)))
def test_fuzz_study_files(capsys, mode, study_mutations, curve_mutations):
    fuzz_study_file(capsys, mode, study_mutations, curve_mutations)


@settings(max_examples=10, **FUZZ_SETTINGS)
@given(mode=MODES, options=STUDY_OPTIONS)
def test_fuzz_study_options(capsys, mode, options):
    fuzz_study_options(capsys, mode, options)


@settings(max_examples=5, **FUZZ_SETTINGS)
@given(mode=MODES, store_mutations=st.lists(TEXT_MUTATION, min_size=1, max_size=2))
def test_fuzz_resumed_store(capsys, mode, store_mutations):
    fuzz_resumed_store(capsys, mode, store_mutations)


@pytest.mark.slow
@settings(max_examples=1000, **FUZZ_SETTINGS)
@given(case=st.integers(0, 2), mode=MODES, study_mutations=MUTATIONS,
       curve_mutations=st.lists(TEXT_MUTATION, max_size=2), options=STUDY_OPTIONS,
       store_mutations=st.lists(TEXT_MUTATION, min_size=1, max_size=2))
def test_fuzz_study_thousand(capsys, case, mode, study_mutations, curve_mutations, options,
                             store_mutations):
    if case == 0:
        fuzz_study_file(capsys, mode, study_mutations, curve_mutations)
    elif case == 1:
        fuzz_study_options(capsys, mode, options)
    else:
        fuzz_resumed_store(capsys, mode, store_mutations)
