"""Property-based fuzzing of the CLI (hypothesis): random corrupted corner,
vehicle, SHARK and CSV files (mutated numbers, huge / NaN / overflowing values,
dropped, duplicated and renamed keys, wrong types, nested values, truncated or
garbled bytes) and random option strings, run in-process as the console script.

Every run must: exit 0 or 2; never raise (no traceback); on exit 2 print exactly
one line on stderr, ``error: ...``; write strict JSON (no NaN / Infinity
tokens); and leave no output file behind when it fails.

Also: whatever ``simulate`` rejects in a corrupted vehicle file, ``validate``
rejects with the same line. The normal suite runs a few hundred examples;
``-m slow`` runs 1,000 more (``test_fuzz_thousand``).
"""

from __future__ import annotations

import json
import re
import tempfile
import tomllib
from pathlib import Path

import pytest
import tomli_w
from cli_run import run_cli
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_import import DOUBLE_WISHBONE, shark_report

from suspkit.file_kinds import is_vehicle_table
from suspkit.hardpoints import load_corner

HARDPOINTS = Path(__file__).resolve().parents[1] / "hardpoints"
CORNERS = ("ecoprt_front", "ecoprt_rear", "macpherson_hatchback", "pushrod_fsae",
           "pullrod_fsae")
VEHICLES = ("ecoprt", "ghike_shim")
SHARK_TEXT = shark_report(load_corner(HARDPOINTS / "ecoprt_front.toml"), DOUBLE_WISHBONE)
CSV_TEXT = "name,x,y,z\n" + "\n".join(
    f"{name},{p[0]:.3f},{p[1]:.3f},{p[2]:.3f}"
    for name, p in {"wheel_center": load_corner(HARDPOINTS / "ecoprt_front.toml")
                    .wheel_center_mm, **load_corner(HARDPOINTS / "ecoprt_front.toml")
                    .points}.items()
    if not name.startswith("damper")) + "\n"

# Odd values a hostile user (or a broken exporter) writes.
ODD_VALUES = st.one_of(
    st.sampled_from([0, -1, 1, 0.0, -0.0, 1e-300, 1e200, -1e200, 1e308, 10 ** 400,
                     -(10 ** 400), 2 ** 63, True, False, "", "1.0", "mm", "nan",
                     [], [1.0], [[1.0, 2.0, 3.0]], [1.0, 2.0], [1.0, 2.0, 3.0, 4.0],
                     ["mm"], {"a": 1.0}, {}, [True, 1.0, 2.0], "x" * 5000, "a\x00b",
                     "../" * 40, "/", "."]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10 ** 30), max_value=10 ** 30),
    st.text(max_size=6),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=3, max_size=3),
)
KEY_CHARS = st.text(alphabet="abcxyz_09", min_size=1, max_size=3)
GARBAGE = st.sampled_from(["nan", "inf", "-inf", "1e999", "9" * 400, "", "-", "1,000.5",
                           "0x10", "1e-400", "abc", "1.0.0", "  ", "\x00", "é", "[1]"])

# one structured mutation of a TOML tree, or one byte-level corruption of its text
TREE_MUTATION = st.one_of(
    st.tuples(st.just("value"), st.integers(0, 10 ** 6), ODD_VALUES),
    st.tuples(st.just("drop"), st.integers(0, 10 ** 6)),
    st.tuples(st.just("rename"), st.integers(0, 10 ** 6), KEY_CHARS),
    st.tuples(st.just("nest"), st.integers(0, 10 ** 6), st.integers(1, 40)),
)
TEXT_MUTATION = st.one_of(
    st.tuples(st.just("truncate"), st.integers(0, 10 ** 6)),
    st.tuples(st.just("duplicate_line"), st.integers(0, 10 ** 6)),
    st.tuples(st.just("bytes"), st.integers(0, 10 ** 6), st.binary(min_size=1, max_size=6)),
    st.tuples(st.just("number"), st.integers(0, 10 ** 6), GARBAGE),
    st.tuples(st.just("deep"), st.integers(0, 10 ** 6)),
)
MUTATIONS = st.lists(st.one_of(TREE_MUTATION, TEXT_MUTATION), min_size=1, max_size=3)


def _paths(tree, prefix=()):
    """Every (path to a value) in a TOML tree, tables and arrays included."""
    out = []
    items = tree.items() if isinstance(tree, dict) else enumerate(tree)
    for key, value in items:
        out.append((*prefix, key))
        if isinstance(value, dict | list):
            out += _paths(value, (*prefix, key))
    return out


def _parent(tree, path):
    for key in path[:-1]:
        tree = tree[key]
    return tree


def _mutate_tree(tree: dict, mutation) -> dict:
    paths = _paths(tree)
    if not paths:
        return tree
    path = paths[mutation[1] % len(paths)]
    parent, key = _parent(tree, path), path[-1]
    kind = mutation[0]
    if kind == "value":
        parent[key] = mutation[2]
    elif kind == "drop":
        del parent[key]
    elif kind == "rename" and isinstance(parent, dict):
        parent[f"{key}{mutation[2]}"] = parent.pop(key)
    elif kind == "nest":
        value = parent[key]
        for _ in range(mutation[2]):
            value = [value]
        parent[key] = value
    return tree


def _mutate_text(text: str, mutation) -> str | bytes:
    kind, at = mutation[0], mutation[1]
    if kind == "truncate":
        data = text.encode()
        return data[:at % (len(data) + 1)]
    lines = text.splitlines(keepends=True) or [""]
    if kind == "duplicate_line":
        line = lines[at % len(lines)]
        return "".join(lines[:at % len(lines)] + [line] + lines[at % len(lines):])
    if kind == "bytes":
        data = text.encode()
        where = at % (len(data) + 1)
        return data[:where] + mutation[2] + data[where:]
    if kind == "number":
        numbers = list(re.finditer(r"-?\d+(\.\d+)?(e-?\d+)?", text))
        if not numbers:
            return text
        m = numbers[at % len(numbers)]
        return text[:m.start()] + mutation[2] + text[m.end():]
    if kind == "deep":
        line = at % len(lines)
        return "".join(lines[:line] + ["deep = " + "[" * 3000 + "]" * 3000 + "\n"]
                       + lines[line:])
    return text


def _corrupt_toml(text: str, mutations) -> str | bytes:
    """Apply the mutations: tree mutations through a parse and tomli_w, text ones to
    the bytes (a text that no longer parses takes only text mutations)."""
    content: str | bytes = text
    for mutation in mutations:
        if mutation[0] in ("value", "drop", "rename", "nest") and isinstance(content, str):
            try:
                content = tomli_w.dumps(_mutate_tree(tomllib.loads(content), mutation))
            except (tomllib.TOMLDecodeError, TypeError, ValueError, RecursionError):
                continue
        elif isinstance(content, str):
            content = _mutate_text(content, mutation)
        else:                                   # bytes: only byte-level corruption
            content = content[:mutation[1] % (len(content) + 1)]
    return content


def _write(path: Path, content: str | bytes) -> Path:
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    return path


def _strict_json(text: str):
    def refuse(token):
        raise AssertionError(f"non-strict JSON token {token}")
    return json.loads(text, parse_constant=refuse)


def _files(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if p.is_file()] if folder.exists() else []


def _check(result, args, out: Path | None = None):
    """The invariants of every run."""
    where = f"suspkit {' '.join(map(str, args))}\n{result.output[-2000:]}"
    assert result.code in (0, 2), where
    assert "Traceback" not in result.output, where
    if result.code == 2:
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), where
        if out is not None:
            assert not _files(out), f"{where}\nleft {_files(out)}"
    else:
        for path in _files(out) if out is not None else []:
            if path.suffix == ".json":
                _strict_json(path.read_text())


def _run(capsys, *args, out: Path | None = None):
    try:
        result = run_cli(capsys, *args)
    except Exception as err:            # a traceback: the CLI let an exception through
        raise AssertionError(f"suspkit {' '.join(map(str, args))} raised "
                             f"{type(err).__name__}: {err}") from err
    _check(result, args, out)
    return result


def _vehicle_text(name: str, folder: Path) -> str:
    """The shipped vehicle file with its corners copied into ``folder``."""
    data = tomllib.loads((HARDPOINTS / f"{name}.toml").read_text())
    for axle in ("front", "rear"):
        corner = data[axle].get("corner")
        if corner:
            (folder / corner).write_text((HARDPOINTS / corner).read_text())
    return (HARDPOINTS / f"{name}.toml").read_text()


FUZZ_SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                          HealthCheck.too_slow])


def fuzz_corner(capsys, corner: str, mutations, command: str):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        content = _corrupt_toml((HARDPOINTS / f"{corner}.toml").read_text(), mutations)
        path = _write(folder / "corner.toml", content)
        if command == "validate":
            _run(capsys, "validate", path)
        else:
            out = folder / "out"
            _run(capsys, "sweep", path, "--out", out, "--format", "csv,json", "--steps=5",
                 "--bump=-5:5", out=out)


def fuzz_vehicle(capsys, vehicle: str, mutations, corner_mutations, command: str):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        content = _corrupt_toml(_vehicle_text(vehicle, folder), mutations)
        path = _write(folder / "vehicle.toml", content)
        if corner_mutations and vehicle == "ecoprt":
            front = folder / "ecoprt_front.toml"
            _write(front, _corrupt_toml(front.read_text(), corner_mutations))
        if command == "design":
            result = _run(capsys, "design", path, "--json")
            if result.code == 0:
                _strict_json(result.stdout)
        else:
            _run(capsys, "validate", path)


def fuzz_import(capsys, kind: str, mutations, name: str | None):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        text = SHARK_TEXT if kind == "shark" else CSV_TEXT
        content = text
        for mutation in mutations:
            content = (_mutate_text(content, mutation) if isinstance(content, str)
                       else content[:mutation[1] % (len(content) + 1)])
        path = _write(folder / f"input.{'txt' if kind == 'shark' else 'csv'}", content)
        out = folder / "out"
        out.mkdir()
        args = ["import", path, "--out", out / "corner.toml"]
        if kind == "csv":
            args += ["--radius", "207.01"]
        if name is not None:
            args += ["--name", name]
        result = _run(capsys, *args, out=out)
        if result.code == 0:             # what import writes, validate reads
            _run(capsys, "validate", out / "corner.toml")


OPTION_TEXT = st.one_of(GARBAGE, st.floats(allow_nan=True, allow_infinity=True).map(str),
                        st.text(max_size=8),
                        st.tuples(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6))
                        .map(lambda ab: f"{ab[0]:g}:{ab[1]:g}"))
SWEEP_OPTIONS = st.lists(st.tuples(st.sampled_from(["--bump", "--roll", "--steer", "--steps",
                                                    "--travel", "--wheelbase", "--format",
                                                    "--axle"]), OPTION_TEXT),
                         min_size=1, max_size=3)


def fuzz_sweep_options(capsys, options):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        args = ["sweep", HARDPOINTS / "ecoprt_front.toml", "--out", out]
        for option, value in options:
            args.append(f"{option}={value}")
        if not any(o == "--steps" for o, _ in options):
            args.append("--steps=3")
        if not any(o == "--format" for o, _ in options):
            args += ["--format", "csv,json"]
        steps = [v for o, v in options if o == "--steps"]
        if steps and re.fullmatch(r"\s*\d+\s*", steps[-1]) and int(steps[-1]) > 200:
            return                               # a legal but long sweep: not a fuzz case
        _run(capsys, *args, out=out)


MANEUVERS = st.sampled_from(["straight", "step-steer", "rough-road", "j-turn", "split-mu",
                             "fishhook", "ramp-steer", "constant-radius", "warp", "",
                             "ROUGH_ROAD"])
DURATIONS = st.sampled_from(["0.05", "0.1", "0", "-1", "nan", "1e400", "abc", "0.2"])


def fuzz_simulate(capsys, maneuver, duration, options):
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        args = ["simulate", HARDPOINTS / "ghike_shim.toml", "-m", maneuver,
                f"--duration-s={duration}", "--out", out]
        args += [f"{option}={value}" for option, value in options]
        _run(capsys, *args, out=out)


SIMULATE_OPTIONS = st.lists(st.tuples(st.sampled_from(["--speed-kmh", "--steer-deg", "--mu",
                                                       "--road-class", "--decel-g",
                                                       "--variant", "--rate-deg-s",
                                                       "--hand-wheel-deg", "--radius-m"]),
                                       OPTION_TEXT),
                            max_size=2)


# ---- the normal suite: a few hundred examples ----------------------------------------

@settings(max_examples=80, **FUZZ_SETTINGS)
@given(corner=st.sampled_from(CORNERS), mutations=MUTATIONS,
       command=st.sampled_from(["validate", "validate", "sweep"]))
def test_fuzz_corner_files(capsys, corner, mutations, command):
    fuzz_corner(capsys, corner, mutations, command)


@settings(max_examples=60, **FUZZ_SETTINGS)
@given(vehicle=st.sampled_from(VEHICLES), mutations=MUTATIONS,
       corner_mutations=st.one_of(st.just([]), MUTATIONS),
       command=st.sampled_from(["validate", "design"]))
def test_fuzz_vehicle_files(capsys, vehicle, mutations, corner_mutations, command):
    fuzz_vehicle(capsys, vehicle, mutations, corner_mutations, command)


@settings(max_examples=60, **FUZZ_SETTINGS)
@given(kind=st.sampled_from(["shark", "csv"]),
       mutations=st.lists(TEXT_MUTATION, min_size=1, max_size=3),
       name=st.one_of(st.none(), st.text(max_size=6)))
def test_fuzz_shark_and_csv_imports(capsys, kind, mutations, name):
    fuzz_import(capsys, kind, mutations, name)


@settings(max_examples=60, **FUZZ_SETTINGS)
@given(options=SWEEP_OPTIONS)
def test_fuzz_sweep_options(capsys, options):
    fuzz_sweep_options(capsys, options)


@settings(max_examples=15, **FUZZ_SETTINGS)
@given(maneuver=MANEUVERS, duration=DURATIONS, options=SIMULATE_OPTIONS)
def test_fuzz_simulate_options(capsys, maneuver, duration, options):
    fuzz_simulate(capsys, maneuver, duration, options)


# simulate's load-time rejections that are no fault of the file for validate: a vehicle
# file without inertias is complete for design, only the dynamics model needs them
DYNAMICS_ONLY = ("the dynamics model needs",)


def _reads_as_vehicle(path: Path) -> bool:
    """Whether ``validate`` reads the file as a vehicle file (not a corner)."""
    try:
        return is_vehicle_table(tomllib.loads(path.read_text(encoding="utf-8")))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, RecursionError, ValueError):
        return False


def fuzz_validate_like_simulate(capsys, mutations):
    """Whatever simulate rejects in a vehicle file, validate rejects with the same line."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        path = _write(folder / "vehicle.toml",
                      _corrupt_toml((HARDPOINTS / "ghike_shim.toml").read_text(), mutations))
        out = folder / "out"
        validated = _run(capsys, "validate", path)
        simulated = _run(capsys, "simulate", path, "-m", "straight", "--duration-s=0.05",
                         "--out", out, out=out)
        if validated.code == 2 and not _reads_as_vehicle(path):
            assert simulated.code == 2        # validate took it for a corner file
        elif validated.code == 2:
            assert simulated.stderr == validated.stderr, (simulated.stderr, validated.stderr)
        elif simulated.code == 2 and simulated.stderr.startswith(f"error: {path}"):
            assert any(reason in simulated.stderr for reason in DYNAMICS_ONLY), \
                f"simulate rejects what validate accepts: {simulated.stderr}"


@settings(max_examples=20, **FUZZ_SETTINGS)
@given(mutations=MUTATIONS)
def test_fuzz_validate_rejects_what_simulate_rejects(capsys, mutations):
    fuzz_validate_like_simulate(capsys, mutations)


# ---- 1,000 more, deselected by default ---------------------------------------------------

@pytest.mark.slow
@settings(max_examples=1000, **FUZZ_SETTINGS)
@given(case=st.integers(0, 5), corner=st.sampled_from(CORNERS),
       vehicle=st.sampled_from(VEHICLES), mutations=MUTATIONS,
       corner_mutations=st.one_of(st.just([]), MUTATIONS),
       text_mutations=st.lists(TEXT_MUTATION, min_size=1, max_size=3),
       kind=st.sampled_from(["shark", "csv"]), name=st.one_of(st.none(), st.text(max_size=6)),
       options=SWEEP_OPTIONS, first=st.booleans(), maneuver=MANEUVERS, duration=DURATIONS,
       sim_options=SIMULATE_OPTIONS)
def test_fuzz_thousand(capsys, case, corner, vehicle, mutations, corner_mutations,
                       text_mutations, kind, name, options, first, maneuver, duration,
                       sim_options):
    if case == 0:
        fuzz_corner(capsys, corner, mutations, "validate" if first else "sweep")
    elif case == 1:
        fuzz_vehicle(capsys, vehicle, mutations, corner_mutations,
                     "validate" if first else "design")
    elif case == 2:
        fuzz_import(capsys, kind, text_mutations, name)
    elif case == 3:
        fuzz_sweep_options(capsys, options)
    elif case == 4:
        fuzz_simulate(capsys, maneuver, duration, sim_options)
    else:
        fuzz_validate_like_simulate(capsys, mutations)


# ---- the hydro-pneumatic file keys ------------------------------------------------------
# The [circuit] table of the seed-004 truck and of a vehicle file on struts: its keys set
# to hostile values (odd types, zero, negative, tiny, huge), including keys the shipped
# files leave at their defaults; validate, design (both files: the vehicle reader reads
# the truck's layout) and a short simulate (the truck) must each exit 0 or 2 with one
# line, never a traceback.
HYDRO_FILES = ("hydropneumatic_truck", "ghike_shim_hydro")
HYDRO_KEYS = tuple(("circuit", key) for key in (
    "configuration", "gas_volume_m3", "polytropic_index", "ambient_pressure_Pa",
    "discharge_coefficient", "oil_density_kg_m3", "line_laminar_Pa_s_per_m3",
    "line_turbulent_Pa_s2_per_m6", "front_arb_Nm_per_rad", "rear_arb_Nm_per_rad")) + tuple(
    ("circuit", strut, key) for strut in ("front_strut", "rear_strut")
    for key in ("bore_m", "rod_m", "damping_N_s_per_m", "orifice_area_m2", "check_area_m2"))
HYDRO_VALUES = st.one_of(
    ODD_VALUES,
    st.sampled_from([0.0, -1.0, 1e-12, 1e-6, 1e-4, 1e-3, 0.02, 0.5, 0.7, 1.0, 1.4, 2.0, 860.0,
                     1e3, 1e7, 1e12, -1e7, 101325.0, "U1", "U1bar", "C1r", "C3",
                     "roll-plane", "pitch-plane", "x"]),
    st.floats(-1e6, 1e6))
HYDRO_EDITS = st.lists(st.tuples(st.integers(0, len(HYDRO_KEYS) - 1), HYDRO_VALUES),
                       min_size=1, max_size=3)


def fuzz_hydro(capsys, name: str, edits, command: str):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        text = (HARDPOINTS / f"{name}.toml").read_text()     # neither file has corners
        tree = tomllib.loads(text)
        for index, value in edits:
            *parents, key = HYDRO_KEYS[index]
            table = tree
            for part in parents:
                table = table.setdefault(part, {})
            table[key] = value
        path = _write(folder / "vehicle.toml", tomli_w.dumps(tree))
        if command == "validate":
            _run(capsys, "validate", path)
        elif command == "design":
            result = _run(capsys, "design", path, "--json")
            if result.code == 0:
                _strict_json(result.stdout)
        else:
            out = folder / "out"
            maneuver = "steady-turn" if name == "hydropneumatic_truck" else "straight"
            result = _run(capsys, "simulate", path, "-m", maneuver, "--duration-s=0.05",
                          "--out", out, out=out)
            if result.code == 0:                  # no NaN series: every cell a number
                rows = (out / "timeseries.csv").read_text().splitlines()
                assert all("" not in row.split(",") for row in rows[1:]), \
                    f"{edits}: empty cells in timeseries.csv"


@settings(max_examples=40, **FUZZ_SETTINGS)
@given(name=st.sampled_from(HYDRO_FILES), edits=HYDRO_EDITS,
       command=st.sampled_from(["validate", "design", "simulate"]))
def test_fuzz_hydropneumatic_keys(capsys, name, edits, command):
    fuzz_hydro(capsys, name, edits, command)


@pytest.mark.slow
@settings(max_examples=1000, **FUZZ_SETTINGS)
@given(name=st.sampled_from(HYDRO_FILES), edits=HYDRO_EDITS,
       command=st.sampled_from(["validate", "design", "simulate"]))
def test_fuzz_hydropneumatic_keys_thousand(capsys, name, edits, command):
    fuzz_hydro(capsys, name, edits, command)
