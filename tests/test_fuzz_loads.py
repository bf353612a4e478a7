"""Property-based fuzzing of ``suspkit loads`` and ``suspkit kc`` (the
hypothesis harness of tests/test_fuzz.py): corrupted load-case tables
(``--cases``), corrupted ``[bushings]`` tables of a corner, hostile case names
and random option strings, run in-process as the console script.

The invariants are test_fuzz.py's: exit 0 or 2, never a traceback, on exit 2
exactly one ``error: ...`` line and no output left behind, strict JSON; and
here also: nothing written outside ``--out`` (the run's folder is alone in a
fresh temporary folder). The normal suite runs the default examples;
``-m slow`` runs 1,000 more (``test_fuzz_loads_thousand``).
"""

from __future__ import annotations

import re
import tempfile
from pathlib import Path

import pytest
import tomli_w
from hypothesis import given, settings
from hypothesis import strategies as st
from test_fuzz import (
    FUZZ_SETTINGS,
    HARDPOINTS,
    MUTATIONS,
    ODD_VALUES,
    OPTION_TEXT,
    _corrupt_toml,
    _run,
    _write,
)

BUSHED = HARDPOINTS / "ecoprt_front_bushed.toml"
VEHICLE = HARDPOINTS / "ecoprt.toml"
CASES_TEXT = """\
[cases.kerb]
description = "kerb strike"
fz_N = 4000.0
fy_N = 2500.0
fx_N = -800.0
brake_torque_on = "chassis"

[cases.drive]
fz_N = 2500.0
fx_N = 1200.0
drive_torque_on = "upright"
aligning_moment_Nm = 20.0

[cases.impact]
fz_N = 3000.0
fx_N = -1500.0
longitudinal_at = "center"
"""
G_CASES_TEXT = """\
[cases.bump]
vertical_g = 2.5

[cases.brake_turn]
longitudinal_g = -0.8
lateral_g = -0.6
brake_torque_on = "chassis"
mz_Nm = -30.0
"""
SAFE_NAMES = st.from_regex(r"[A-Za-z0-9][A-Za-z0-9_-]{0,10}", fullmatch=True)
CASE_VALUES = st.one_of(st.floats(-5000.0, 5000.0), ODD_VALUES)
SOME_MUTATIONS = st.one_of(st.just([]), MUTATIONS)
CASE_NAMES = st.one_of(SAFE_NAMES, st.sampled_from(["../victim", "a/b", "", ".", "..", "envelope",
                                        "Envelope", "report", "Bump", "kc", "x" * 200,
                                        "a\\b", "con", "é", " lead", "-x", "ok_name"]),
                       st.text(max_size=8))
STEPS = re.compile(r"\s*\+?\d+\s*")


def _command(capsys, root: Path, *args):
    """Run with ``--out ROOT/run/out``; nothing may appear in ROOT but the
    inputs and what is under that folder."""
    inputs = {p for p in root.rglob("*") if p.is_file()}
    out = root / "run" / "out"
    result = _run(capsys, *args, "--out", out, out=out)
    outside = [p for p in root.rglob("*") if p.is_file() and p not in inputs
               and out not in p.parents]
    assert not outside, f"suspkit {' '.join(map(str, args))} wrote {outside}"
    return result


def fuzz_cases(capsys, mutations, g_cases: bool, command: str):
    """A corrupted cases table through loads (every case it holds) or kc
    (one named case); in g with the vehicle, else explicit loads alone."""
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        path = _write(root / "cases.toml",
                      _corrupt_toml(G_CASES_TEXT if g_cases else CASES_TEXT, mutations))
        vehicle = ["--vehicle", VEHICLE, "--axle", "front"] if g_cases else []
        if command == "loads":
            _command(capsys, root, "loads", BUSHED, *vehicle, "--cases", path,
                     *(["--case", "brake_turn"] if g_cases else []), "--steps", "2",
                     "--bump=-5:5")
        else:
            _command(capsys, root, "kc", BUSHED, *vehicle, "--cases", path, "--case",
                     "brake_turn" if g_cases else "kerb", "--steps", "2", "--bump=-5:5")


def fuzz_case_name(capsys, name: str, value):
    """A case of any name (and an odd value of one key): a safe file name in
    --out, or one line and exit 2."""
    try:
        text = tomli_w.dumps({"cases": {name: {"fz_N": 2000.0, "fy_N": value}}})
    except (TypeError, ValueError):
        return                                   # not writable as TOML: no input file
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        path = _write(root / "cases.toml", text)
        _command(capsys, root, "loads", BUSHED, "--cases", path, "--steps", "2", "--bump=-5:5")


def fuzz_bushings(capsys, mutations, command: str):
    """A corrupted bushed corner (its [bushings] and the rest) through kc or
    loads with explicit cases."""
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        corner = _write(root / "corner.toml", _corrupt_toml(BUSHED.read_text(), mutations))
        if command == "kc":
            _command(capsys, root, "kc", corner, "--steps", "2", "--bump=-5:5")
        else:
            cases = _write(root / "cases.toml", CASES_TEXT)
            _command(capsys, root, "loads", corner, "--cases", cases, "--case", "kerb",
                     "--steps", "2", "--bump=-5:5")


VALID_OPTIONS = {"--bump": ["-30:30", "-5:5", "0:10", "-50:-49"], "--steps": ["2", "3"],
                 "--axle": ["front", "rear"], "--axial-split": ["equal", "front", "rear", "0.3"],
                 "--case": ["static", "braking", "pothole", "cornering_outer"]}
LOADS_OPTIONS = st.lists(st.sampled_from(sorted(VALID_OPTIONS)).flatmap(
    lambda option: st.tuples(st.just(option), st.one_of(
        OPTION_TEXT, st.sampled_from(VALID_OPTIONS[option])))), min_size=1, max_size=3)


def fuzz_options(capsys, command: str, options):
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        args = [command, BUSHED, "--vehicle", VEHICLE]
        args += [f"{option}={value}" for option, value in options
                 if command == "loads" or option != "--axial-split"]
        if not any(o == "--axle" for o, _ in options):
            args.append("--axle=front")
        steps = [v for o, v in options if o == "--steps"]
        if not steps:
            args.append("--steps=2")
        elif STEPS.fullmatch(steps[-1]) and int(steps[-1]) > 12:
            return                              # a legal but long run: not a fuzz case
        if not any(o == "--case" for o, _ in options):
            args.append("--case=static")
        _command(capsys, root, *args)


# ---- the normal suite ---------------------------------------------------------------

@settings(max_examples=12, **FUZZ_SETTINGS)
@given(mutations=SOME_MUTATIONS, g_cases=st.booleans(),
       command=st.sampled_from(["loads", "loads", "kc"]))
def test_fuzz_case_tables(capsys, mutations, g_cases, command):
    fuzz_cases(capsys, mutations, g_cases, command)


@settings(max_examples=12, **FUZZ_SETTINGS)
@given(name=CASE_NAMES, value=CASE_VALUES)
def test_fuzz_case_names(capsys, name, value):
    fuzz_case_name(capsys, name, value)


@settings(max_examples=20, **FUZZ_SETTINGS)
@given(mutations=SOME_MUTATIONS, command=st.sampled_from(["kc", "loads"]))
def test_fuzz_bushings(capsys, mutations, command):
    fuzz_bushings(capsys, mutations, command)


@settings(max_examples=20, **FUZZ_SETTINGS)
@given(command=st.sampled_from(["loads", "kc"]), options=LOADS_OPTIONS)
def test_fuzz_loads_and_kc_options(capsys, command, options):
    fuzz_options(capsys, command, options)


# ---- 1,000 more, deselected by default ---------------------------------------------------

@pytest.mark.slow
@settings(max_examples=1000, **FUZZ_SETTINGS)
@given(case=st.integers(0, 3), mutations=SOME_MUTATIONS, first=st.booleans(),
       command=st.sampled_from(["loads", "kc"]), name=CASE_NAMES, value=CASE_VALUES,
       options=LOADS_OPTIONS)
def test_fuzz_loads_thousand(capsys, case, mutations, first, command, name, value, options):
    if case == 0:
        fuzz_cases(capsys, mutations, first, command)
    elif case == 1:
        fuzz_case_name(capsys, name, value)
    elif case == 2:
        fuzz_bushings(capsys, mutations, command)
    else:
        fuzz_options(capsys, command, options)
