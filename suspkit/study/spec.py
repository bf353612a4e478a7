"""The study file (``STUDY.toml``): design variables, targets, packaging and
the mode (optimize, tolerance, doe), read and checked by the project's
validation reader so every mistake is one line naming the file and key.

Layout (lengths mm, angles deg, left corner, ISO frame)::

    corner = "front.toml"            # relative to the study file
    vehicle = "car.toml", axle = "front"   # design / load targets (corner: the axle's)
    mode = "optimize"                # optimize | tolerance | doe
    [sweep]   bump_mm = [-40, 40], steps = 9, roll_deg = [-3, 3], rack_mm = [-30, 30]
    [[variable]]  points = ["lca_front", "lca_rear"], axis = "z" (or [dx, dy, dz]),
                  signs = [1, -1], bounds_mm = [-20, 20], tolerance_mm = 0.5
                  | points = [...], rotate = "z", about = "lca_front" | [x, y, z],
                  bounds_deg = [-3, 3], tolerance_deg = 0.1
    [[target]]    column = "camber_deg", travel_mm = [-40, 40]
                  (or roll_deg = [-2, 2] / rack_mm = [-20, 20]: a roll / steer column),
                  value = -1.0 | reference = "original.toml", tolerance = 0.01, weight = 1
                  | design = "vehicle.roll_gradient_deg_per_g", value = 8.5, tolerance = 0.1
                  | load = "tie_rod_N", case = "bump", peak = "abs", travel_mm, value
    [[keep_in]] / [[keep_out]]  point = "uca_outer", min_mm = [..], max_mm = [..]
    [[min_length]]  from = "uca_front", to = "uca_outer", min_mm = 150
    [optimize]  starts = 4, seed = 0
    [tolerance] samples = 256, seed = 0, preset = "fs-shop", nudge = false
    [doe]       method = "lhs" | "sobol", samples = 64, seed = 0
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from suspkit.files import read_text
from suspkit.hardpoints import Corner, load_corner, read_toml
from suspkit.study.design_targets import design_outputs, exact_outputs, with_corner
from suspkit.study.load_targets import PEAKS, LoadOutput
from suspkit.study.sweeps import INPUTS, columns_of, fixed_at_design, target_columns
from suspkit.validation import Reader, join_key
from suspkit.vehicle import AXLES, Vehicle, load_vehicle

MODES = ("optimize", "tolerance", "doe")
AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
TOP_KEYS = ("name", "corner", "vehicle", "axle", "mode", "sweep", "variable", "target",
            "keep_in", "keep_out", "min_length", "optimize", "tolerance", "doe")
#: a curve target's range key on each sweep
RANGE_KEYS = {"bump": "travel_mm", "roll": "roll_deg", "steer": "rack_mm"}


@dataclass(frozen=True)
class Variable:
    """Points moved together by the variable's value: ``kind`` "translate"
    (mm along the unit ``direction``, each point times its sign in
    ``signs``) or "rotate" (deg about the unit ``direction`` through
    ``center_mm``); within ``bounds`` of the file (mm or deg, ``unit``);
    ``tolerance`` the shop's +- tolerance (tolerance mode: normal, 3 sigma)."""

    name: str
    points: tuple[str, ...]
    direction: tuple[float, float, float]
    bounds: tuple[float, float]
    tolerance: float
    kind: str = "translate"
    signs: tuple[float, ...] = ()
    center_mm: tuple[float, float, float] | None = None

    @property
    def unit(self) -> str:
        return "deg" if self.kind == "rotate" else "mm"


@dataclass(frozen=True)
class TargetCurve:
    """Column values wanted at the sweep states within ``travel_mm`` (a
    constant, a reference corner's curve, or a measured curve interpolated
    linearly onto the states; ``values`` per state) with a tolerance (column
    units) and a weight."""

    column: str
    travel_mm: tuple[float, float]
    values: np.ndarray
    states: np.ndarray        # indices into the sweep's travels
    tolerance: float
    weight: float
    kind: str = "curve"       # "curve" (a sweep column), "design" (a design-chain value), "load"
    output: LoadOutput | None = None     # "load": the peak force it takes
    sweep: str = "bump"       # a curve's sweep: "bump" (travel_mm), "roll" (deg), "steer" (rack mm)


@dataclass(frozen=True)
class Box:
    point: str
    low_mm: np.ndarray
    high_mm: np.ndarray
    keep_out: bool


@dataclass(frozen=True)
class MinLength:
    a: str
    b: str
    min_mm: float


@dataclass(frozen=True)
class Study:
    name: str
    source: str
    corner: Corner
    mode: str
    travel_mm: np.ndarray
    variables: tuple[Variable, ...]
    targets: tuple[TargetCurve, ...]
    boxes: tuple[Box, ...]
    min_lengths: tuple[MinLength, ...]
    starts: int
    samples: int
    seed: int
    doe_method: str
    vehicle: Vehicle | None = None     # with design targets: the candidate goes on ``axle``
    axle: str = "front"
    nudge: bool = False                # tolerance: also the nominal nudge that maximises yield
    roll_deg: np.ndarray | None = None   # the roll sweep's angles (deg), roll targets
    rack_mm: np.ndarray | None = None    # the steer sweep's racks (mm), steer targets

    def inputs(self, sweep: str) -> np.ndarray:
        """The states of a target's sweep: travels (mm), rolls (deg) or racks (mm)."""
        return {"bump": self.travel_mm, "roll": self.roll_deg, "steer": self.rack_mm}[sweep]

    @property
    def wheelbase_mm(self) -> float | None:
        """The vehicle's wheelbase (steer targets' Ackermann), None without one."""
        return None if self.vehicle is None else self.vehicle.wheelbase_m * 1000.0

    @property
    def lower(self) -> np.ndarray:
        return np.array([v.bounds[0] for v in self.variables])

    @property
    def upper(self) -> np.ndarray:
        return np.array([v.bounds[1] for v in self.variables])


def _pair(read: Reader, table: dict, key: str, prefix: str, default=None, *,
          single: bool = False) -> tuple[float, float]:
    """``[min, max]`` with min < max (``single``: min <= max, [s, s] is one state)."""
    value = table.get(key, default)
    full = f"{prefix}.{key}"
    if value is None:
        read.fail(full, "missing: give [min, max]")
    if not isinstance(value, list) or len(value) != 2:
        read.fail(full, "must be [min, max]")
    low, high = (read.value_number(v, full) for v in value)
    if low > high or (low == high and not single):
        what = "at most" if single else "less than"
        read.fail(full, f"bounds reversed or empty: min {low:g} must be {what} max {high:g}")
    return low, high


def _whole(read: Reader, table: dict, key: str, prefix: str, default: int,
           bounds: tuple[int, int]) -> int:
    """A whole number within ``bounds`` (``default`` when absent); 3.7 is an error,
    not 3."""
    value = read.number(table, key, prefix, required=False, default=default, bounds=bounds)
    if value != int(value):
        read.fail(f"{prefix}.{key}", f"must be a whole number, got {value:g}")
    return int(value)


def _unique_names(read: Reader, variables: list[Variable], declared: int) -> None:
    """Two variables of one name are an error (history.csv names columns by them)."""
    seen: dict[str, int] = {}
    for i, v in enumerate(variables):
        if v.name in seen:
            where = (f"variable[{i}].name" if i < declared
                     else "tolerance.preset")
            read.fail(where, f"{v.name!r} names another variable (variable[{seen[v.name]}]): "
                      "give each variable its own name")
        seen[v.name] = i


def _array_of_tables(read: Reader, data: dict, key: str) -> list[dict]:
    value = data.get(key, [])
    if not isinstance(value, list) or not all(isinstance(t, dict) for t in value):
        read.fail(key, f"must be an array of tables ([[{key}]])")
    return value


def _point(read: Reader, corner: Corner, name, key: str) -> str:
    if not isinstance(name, str) or name not in corner.points:
        read.fail(key, f"no point {name!r} in the corner (one of {', '.join(corner.points)})")
    return name


# shop tolerance presets: +- mm (3 sigma) on every coordinate of every point
PRESETS_MM = {
    "fs-shop": 0.5,       # a student team's welded frame on a jig, machined brackets
    "prototype": 1.0,     # hand-built, tacked on a flat table
    "production": 0.2,    # fixtured production chassis, CNC brackets
}
PRESET_RANGE = 10.0       # a preset variable's bounds: +- this many tolerances (the nudge)


def preset_variables(corner: Corner, tolerance_mm: float, declared: list[Variable]
                     ) -> list[Variable]:
    """One x, y and z translation of every point at the preset's tolerance,
    except a coordinate the study declares as a single-point variable."""
    own = {(v.points[0], v.direction) for v in declared
           if v.kind == "translate" and len(v.points) == 1}
    return [Variable(f"{point}.{axis}", (point,), direction,
                     (-PRESET_RANGE * tolerance_mm, PRESET_RANGE * tolerance_mm), tolerance_mm,
                     signs=(1.0,))
            for point in corner.points for axis, direction in AXES.items()
            if (point, direction) not in own]


VARIABLE_KEYS = ("name", "points", "axis", "signs", "bounds_mm", "tolerance_mm", "rotate",
                 "about", "bounds_deg", "tolerance_deg")


def _direction(read: Reader, value, key: str) -> tuple[float, float, float]:
    if isinstance(value, str):
        if value not in AXES:
            read.fail(key, f"must be x, y, z or [dx, dy, dz], got {value!r}")
        return AXES[value]
    d = np.array(read.vector(value, key))
    if not np.linalg.norm(d) > 0:
        read.fail(key, "must not be zero")
    return tuple(d / np.linalg.norm(d))


def _variable(read: Reader, corner: Corner, table: dict, prefix: str) -> Variable:
    """A translation (``axis``, ``bounds_mm``, ``tolerance_mm``, optional
    ``signs`` per point) or a rotation (``rotate`` = its axis, ``about`` = a
    point name or [x, y, z] mm, default the points' mean, ``bounds_deg``,
    ``tolerance_deg``) of ``points``."""
    read.keys(table, VARIABLE_KEYS, prefix, required=("points",))
    points = table["points"]
    points = [points] if isinstance(points, str) else points
    if not isinstance(points, list) or not points:
        read.fail(f"{prefix}.points", "must be a point name or a list of them")
    points = tuple(_point(read, corner, p, f"{prefix}.points") for p in points)
    if ("axis" in table) == ("rotate" in table):
        read.fail(f"{prefix}.axis", "give one of axis (a translation) / rotate (a rotation)")
    rotate = "rotate" in table
    unit = "deg" if rotate else "mm"
    wrong = [k for k in (("signs", "bounds_mm", "tolerance_mm") if rotate
                         else ("about", "bounds_deg", "tolerance_deg")) if k in table]
    if wrong:
        what = "rotation" if rotate else "translation"
        read.fail(f"{prefix}.{wrong[0]}", f"does not apply to a {what}")
    key = "rotate" if rotate else "axis"
    direction = _direction(read, table[key], f"{prefix}.{key}")
    bounds = _pair(read, table, f"bounds_{unit}", prefix, [-10.0, 10.0] if not rotate
                   else [-5.0, 5.0])
    if not bounds[0] <= 0.0 <= bounds[1]:
        read.fail(f"{prefix}.bounds_{unit}", "must contain 0 (the file's own position)")
    tol = read.positive(table, f"tolerance_{unit}", prefix, required=False) or 0.1
    signs = tuple(1.0 for _ in points)
    if "signs" in table:
        signs = table["signs"]
        if not isinstance(signs, list) or len(signs) != len(points) or any(
                s not in (1, -1) for s in signs):
            read.fail(f"{prefix}.signs", f"must be a list of {len(points)} values 1 or -1, "
                      "one per point")
        signs = tuple(float(s) for s in signs)
    center = None
    if rotate:
        about = table.get("about")
        if about is None:
            center = tuple(np.mean([corner.points[p] for p in points], axis=0))
        elif isinstance(about, str):
            center = tuple(corner.points[_point(read, corner, about, f"{prefix}.about")])
        else:
            center = tuple(read.vector(about, f"{prefix}.about"))
    label = table[key] if isinstance(table[key], str) else "dir"
    name = read.string(table, "name", prefix, default="+".join(points) + (
        f".rot_{label}" if rotate else f".{label}"))
    return Variable(name, points, direction, bounds, tol, "rotate" if rotate else "translate",
                    signs, tuple(float(c) for c in center) if center is not None else None)


def load_study(path: str | Path) -> Study:
    """Read and check a study file."""
    path = Path(path)
    source = str(path)
    data = read_toml(path)
    read = Reader(source)
    read.keys(data, TOP_KEYS, required=("mode",))
    mode = read.choice(data, "mode", MODES, what="mode")
    vehicle, axle = None, read.choice(data, "axle", AXLES, default="front", what="axle")
    if "vehicle" in data:
        vehicle = load_vehicle(path.parent / read.string(data, "vehicle"))
    corner_name = read.string(data, "corner")
    if corner_name is not None:
        corner = load_corner(path.parent / corner_name)
    elif vehicle is not None and vehicle.axle(axle).corner is not None:
        corner = vehicle.axle(axle).corner
    else:
        read.fail("corner", "missing: name the corner file (or a vehicle file with a "
                  f"corner on its {axle} axle)")
    sweep_table = read.table(data, "sweep", required=False)
    read.keys(sweep_table, ("bump_mm", "steps", "roll_deg", "rack_mm"), "sweep")
    bump = _pair(read, sweep_table, "bump_mm", "sweep", [-50.0, 50.0])
    steps = _whole(read, sweep_table, "steps", "sweep", 11, (2, 401))
    travel = np.linspace(*bump, steps)
    sweep_inputs = {"bump": travel,
                    "roll": np.linspace(*_pair(read, sweep_table, "roll_deg", "sweep",
                                               [-3.0, 3.0]), steps)}
    if "rack_mm" in sweep_table:
        if not corner.steered:
            read.fail("sweep.rack_mm", "the corner is not steered (steered = false)")
        sweep_inputs["steer"] = np.linspace(*_pair(read, sweep_table, "rack_mm", "sweep"), steps)
    wheelbase = None if vehicle is None else vehicle.wheelbase_m * 1000.0

    sections = {m: read.table(data, m, required=False) for m in MODES}
    read.keys(sections["optimize"], ("starts", "seed"), "optimize")
    read.keys(sections["tolerance"], ("samples", "seed", "preset", "nudge"), "tolerance")
    read.keys(sections["doe"], ("method", "samples", "seed"), "doe")
    variables = [_variable(read, corner, table, f"variable[{i}]")
                 for i, table in enumerate(_array_of_tables(read, data, "variable"))]
    declared = len(variables)
    if "preset" in sections["tolerance"]:
        preset = read.choice(sections["tolerance"], "preset", PRESETS_MM, "tolerance",
                             what="preset")
        if mode != "tolerance":
            read.fail("tolerance.preset", f"applies to mode = \"tolerance\", not {mode!r}")
        variables += preset_variables(corner, PRESETS_MM[preset], variables)
    nudge = sections["tolerance"].get("nudge", False)
    if not isinstance(nudge, bool):
        read.fail("tolerance.nudge", f"must be true or false, got {nudge!r}")
    if not variables:
        read.fail("variable", "needs at least one [[variable]] (or a [tolerance] preset)")
    _unique_names(read, variables, declared)

    columns: dict[str, list[str]] = {}
    fixed: dict[str, set[str]] = {}
    references: dict[tuple[str, str], dict] = {}
    targets = []
    for i, table in enumerate(_array_of_tables(read, data, "target")):
        prefix = f"target[{i}]"
        if "design" in table:
            targets.append(_design_target(read, table, prefix, vehicle, axle, corner))
            continue
        if "load" in table:
            targets.append(_load_target(read, table, prefix, vehicle, axle, corner, travel))
            continue
        read.keys(table, ("column", *RANGE_KEYS.values(), "value", "reference", "curve",
                          "tolerance", "weight"), prefix, required=("column",))
        curve = None
        if "curve" in table:
            curve = read_curve(read, table["curve"], f"{prefix}.curve", path.parent)
            given = [k for k in RANGE_KEYS.values() if k in table]
            if given and given[0] != curve[0]:
                read.fail(f"{prefix}.{given[0]}", f"the curve is over {curve[0]}: give its "
                          f"range as {curve[0]}")
            if not given:         # the range: the curve's span, within the sweep
                table = {**table, curve[0]: _span_in(curve[1], sweep_inputs, curve[0])}
        kind = _target_sweep(read, table, prefix, sweep_inputs)
        inputs = sweep_inputs[kind]
        if kind not in columns:
            columns[kind] = target_columns(kind, corner, inputs, wheelbase)
        column = read.choice(table, "column", columns[kind], prefix,
                             what=f"{kind} metric" if kind != "bump" else "metric")
        (lo, hi), states = _range_states(read, table, prefix, RANGE_KEYS[kind], inputs)
        if (None, kind) not in references:
            references[None, kind] = columns_of(kind, corner, inputs, wheelbase)
        empty = states[~np.isfinite(references[None, kind][column][states])]
        if empty.size:
            key = RANGE_KEYS[kind]
            read.fail(f"{prefix}.{key}", f"{column} has no value at {key.rsplit('_', 1)[0]} "
                      f"{', '.join(f'{v:g}' for v in inputs[empty])} "
                      f"{key.rsplit('_', 1)[1]} of the file's corner (an instant center at "
                      "infinity, Ackermann near straight ahead): keep the range off it")
        if np.all(np.abs(inputs[states]) < 1e-9):
            if kind not in fixed:
                fixed[kind] = fixed_at_design(kind, corner, wheelbase)
            if column in fixed[kind]:
                name, unit = INPUTS[kind]
                read.fail(f"{prefix}.{RANGE_KEYS[kind]}", f"{column} at {name.rsplit('_', 1)[0]} "
                          f"0 {unit} (design) is fixed by construction (the file's static "
                          "value; no hardpoint moves it), so the target would always pass or "
                          "never: give states off design, or set the value in the corner file")
        if sum(k in table for k in ("value", "reference", "curve")) != 1:
            read.fail(f"{prefix}.value", "give one of value / reference / curve")
        if curve is not None:
            x = inputs[states]
            if x[0] < curve[1][0] - 1e-9 or x[-1] > curve[1][-1] + 1e-9:
                read.fail(f"{prefix}.{RANGE_KEYS[kind]}", f"range {lo:g}..{hi:g} reaches beyond "
                          f"the curve's {curve[1][0]:g}..{curve[1][-1]:g} (no extrapolation)")
            values = np.interp(x, curve[1], curve[2])
        elif "value" in table:
            values = np.full(states.size, read.number(table, "value", prefix))
        else:
            ref = read.string(table, "reference", prefix)
            if (ref, kind) not in references:
                references[ref, kind] = columns_of(kind, load_corner(path.parent / ref),
                                                   inputs, wheelbase)
            values = references[ref, kind][column][states]
        tolerance = read.positive(table, "tolerance", prefix, required=False) or 1.0
        weight = read.positive(table, "weight", prefix, required=False) or 1.0
        targets.append(TargetCurve(column, (lo, hi), values, states, tolerance, weight,
                                   sweep=kind))
    if not targets:
        read.fail("target", "needs at least one [[target]]")

    boxes = []
    for key in ("keep_in", "keep_out"):
        for i, table in enumerate(_array_of_tables(read, data, key)):
            prefix = f"{key}[{i}]"
            read.keys(table, ("point", "min_mm", "max_mm"), prefix,
                      required=("point", "min_mm", "max_mm"))
            point = _point(read, corner, table["point"], f"{prefix}.point")
            low = np.array(read.vector(table["min_mm"], f"{prefix}.min_mm"))
            high = np.array(read.vector(table["max_mm"], f"{prefix}.max_mm"))
            if not np.all(low < high):
                read.fail(f"{prefix}.min_mm", "bounds reversed: min must be below max on each axis")
            boxes.append(Box(point, low, high, key == "keep_out"))
    lengths = []
    for i, table in enumerate(_array_of_tables(read, data, "min_length")):
        prefix = f"min_length[{i}]"
        read.keys(table, ("from", "to", "min_mm"), prefix, required=("from", "to", "min_mm"))
        lengths.append(MinLength(_point(read, corner, table["from"], f"{prefix}.from"),
                                 _point(read, corner, table["to"], f"{prefix}.to"),
                                 read.positive(table, "min_mm", prefix)))

    own = sections[mode]
    starts = _whole(read, sections["optimize"], "starts", "optimize", 4, (1, 10000))
    samples = _whole(read, own, "samples", mode, 256 if mode == "tolerance" else 64,
                     (2, 10 ** 6))
    seed = _whole(read, own, "seed", mode, 0, (0, 2 ** 31))
    method = read.choice(sections["doe"], "method", ("lhs", "sobol"), "doe", default="lhs",
                         what="method")
    return Study(name=read.string(data, "name", default=path.stem), source=source,
                 corner=corner, mode=mode, travel_mm=travel, variables=tuple(variables),
                 targets=tuple(targets), boxes=tuple(boxes), min_lengths=tuple(lengths),
                 starts=starts, samples=samples, seed=seed, doe_method=method,
                 vehicle=vehicle, axle=axle, nudge=nudge and mode == "tolerance",
                 roll_deg=sweep_inputs["roll"], rack_mm=sweep_inputs.get("steer"))


CURVE_INPUTS = tuple(RANGE_KEYS.values())
MAX_CURVE_POINTS = 100_000


def _span_in(x: np.ndarray, inputs: dict, key: str) -> list[float]:
    """A curve's span clipped to its sweep (the default range of a curve target)."""
    kind = next(k for k, v in RANGE_KEYS.items() if v == key)
    if kind not in inputs:
        return [float(x[0]), float(x[-1])]       # named by _target_sweep
    sweep = inputs[kind]
    low, high = max(float(x[0]), float(sweep[0])), min(float(x[-1]), float(sweep[-1]))
    return [low, high] if low <= high else [float(x[0]), float(x[-1])]   # outside: named


def read_curve(read: Reader, value, key: str, base: Path
               ) -> tuple[str, np.ndarray, np.ndarray]:
    """A curve target's measured curve: (input key, inputs, values). ``value``
    is an inline table ``{travel_mm = [...], value = [...]}`` (or ``roll_deg``
    / ``rack_mm``), or a file relative to the study: ``.toml`` holding those
    two arrays, or ``.csv`` with a header ``travel_mm,<anything>`` (or
    roll_deg / rack_mm) and one (input, value) row per point. Inputs finite
    and strictly increasing, at least two points; values finite."""
    if isinstance(value, str):
        file = base / value
        if file.suffix.lower() == ".csv":
            return _csv_curve(file)
        if file.suffix.lower() != ".toml":
            read.fail(key, f"a curve file is .csv or .toml, got {value!r}")
        return _table_curve(Reader(str(file)), read_toml(file), "")
    if not isinstance(value, dict):
        read.fail(key, "must be a file name (.csv, .toml) or a table "
                  "{travel_mm = [...], value = [...]}")
    return _table_curve(read, value, key)


def _table_curve(read: Reader, table: dict, prefix: str) -> tuple[str, np.ndarray, np.ndarray]:
    given = [k for k in CURVE_INPUTS if k in table]
    read.keys(table, (*CURVE_INPUTS, "value"), prefix, required=("value",))
    if len(given) != 1:
        read.fail(join_key(prefix, "travel_mm"), "give one of travel_mm / roll_deg / rack_mm "
                  "(the curve's inputs)")
    arrays = []
    for k in (given[0], "value"):
        data = table[k]
        if not isinstance(data, list) or not 2 <= len(data) <= MAX_CURVE_POINTS:
            read.fail(join_key(prefix, k), f"must be a list of 2 to {MAX_CURVE_POINTS} numbers")
        arrays.append(np.array([read.value_number(v, join_key(prefix, k)) for v in data]))
    if arrays[0].size != arrays[1].size:
        read.fail(join_key(prefix, "value"), f"holds {arrays[1].size} values for "
                  f"{arrays[0].size} {given[0]} points")
    _increasing(read, arrays[0], join_key(prefix, given[0]))
    return given[0], arrays[0], arrays[1]


def _csv_curve(file: Path) -> tuple[str, np.ndarray, np.ndarray]:
    import csv

    read = Reader(str(file))
    rows = [r for r in csv.reader(read_text(file, expected="a CSV curve").splitlines())
            if r and any(c.strip() for c in r)]
    if not rows or len(rows[0]) != 2 or rows[0][0].strip() not in CURVE_INPUTS:
        read.fail("header", "must be two columns, the first travel_mm, roll_deg or rack_mm "
                  "(e.g. travel_mm,toe_deg)")
    if not 2 < len(rows) <= MAX_CURVE_POINTS + 1:
        read.fail("rows", f"needs 2 to {MAX_CURVE_POINTS} rows of (input, value)")
    points = []
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != 2:
            read.fail(f"row {n}", f"must be two numbers, got {len(row)} cells")
        try:
            numbers = [float(c) for c in row]
        except ValueError:
            read.fail(f"row {n}", f"not a number: {row!r}")
        points.append([read.value_number(v, f"row {n}") for v in numbers])
    x, y = np.array(points).T
    _increasing(read, x, rows[0][0].strip())
    return rows[0][0].strip(), x, y


def _increasing(read: Reader, x: np.ndarray, key: str) -> None:
    if np.any(np.diff(x) <= 0):
        i = int(np.flatnonzero(np.diff(x) <= 0)[0])
        read.fail(key, f"must increase strictly: {x[i]:g} then {x[i + 1]:g}")


def _target_sweep(read: Reader, table: dict, prefix: str, inputs: dict) -> str:
    """Which sweep a curve target is on: the one whose range key it gives
    (``travel_mm`` or none: bump; ``roll_deg``: roll; ``rack_mm``: steer)."""
    given = [kind for kind, key in RANGE_KEYS.items() if key in table]
    if len(given) > 1:
        read.fail(f"{prefix}.{RANGE_KEYS[given[1]]}", "give one range: travel_mm, roll_deg "
                  "or rack_mm")
    kind = given[0] if given else "bump"
    if kind not in inputs:
        read.fail(f"{prefix}.rack_mm", "a steer target needs the steer sweep: give [sweep] "
                  "rack_mm = [min, max]")
    return kind


def _range_states(read: Reader, table: dict, prefix: str, key: str, inputs: np.ndarray
                  ) -> tuple[tuple[float, float], np.ndarray]:
    """A target's range ``key`` (travel_mm, roll_deg, rack_mm; default the
    whole sweep) and the sweep states inside it."""
    unit = key.rsplit("_", 1)[1]
    lo, hi = _pair(read, table, key, prefix, [float(inputs[0]), float(inputs[-1])],
                   single=True)
    if lo < inputs[0] - 1e-9 or hi > inputs[-1] + 1e-9:
        read.fail(f"{prefix}.{key}", f"range {lo:g}..{hi:g} {unit} is outside the sweep "
                  f"{inputs[0]:g}..{inputs[-1]:g} {unit}")
    states = np.flatnonzero((inputs >= lo - 1e-9) & (inputs <= hi + 1e-9))
    if not states.size:
        near = inputs[np.argsort(np.abs(inputs - 0.5 * (lo + hi)))[:2]]
        read.fail(f"{prefix}.{key}", f"holds no sweep state ({lo:g}..{hi:g} {unit} falls between "
                  f"the states {min(near):g} and {max(near):g} {unit}): widen it, add steps, "
                  "or give a curve table")
    return (lo, hi), states


def _load_target(read: Reader, table: dict, prefix: str, vehicle: Vehicle | None, axle: str,
                 corner: Corner, travel: np.ndarray) -> TargetCurve:
    """``load = "tie_rod_N"`` (a force column of the case table), ``case``
    (a built-in load case; one with accelerations needs the study's vehicle),
    ``peak`` (abs | tension | compression), ``travel_mm``, ``value``,
    ``tolerance``, ``weight``: one residual row, N."""
    from suspkit.loads.cases import BUILTIN

    read.keys(table, ("load", "case", "peak", "travel_mm", "value", "tolerance", "weight"),
              prefix, required=("load", "case", "value"))
    case = BUILTIN[read.choice(table, "case", BUILTIN, prefix, what="load case")]
    if vehicle is None and not case.explicit:
        read.fail(f"{prefix}.case", f"case {case.name!r} needs vehicle = \"FILE.toml\" in the "
                  "study (its wheel loads come from the vehicle)")
    peak = read.choice(table, "peak", PEAKS, prefix, default="abs", what="peak")
    span, states = _range_states(read, table, prefix, "travel_mm", travel)
    output = LoadOutput(case, "", peak, tuple(float(t) for t in travel[states]))
    vehicle_now = with_corner(vehicle, axle, corner) if vehicle is not None else None
    if vehicle_now is not None and not exact_outputs(vehicle_now, axle):
        read.fail(f"{prefix}.load", "has no exact derivative for this vehicle (its struts "
                  "take the corner's motion ratio): not a study target")
    column = read.choice(table, "load", output.columns(corner, vehicle_now, axle), prefix,
                         what="force column")
    value = read.number(table, "value", prefix)
    tolerance = read.positive(table, "tolerance", prefix, required=False) or 1.0
    weight = read.positive(table, "weight", prefix, required=False) or 1.0
    return TargetCurve(f"{column} {peak} peak, {case.name}", span, np.array([value]),
                       np.array([0]), tolerance, weight, kind="load",
                       output=replace(output, column=column))


def _design_target(read: Reader, table: dict, prefix: str, vehicle: Vehicle | None, axle: str,
                   corner: Corner) -> TargetCurve:
    """``design = "SECTION.KEY"`` (a design-chain output), ``value``,
    ``tolerance``, ``weight``: one residual row."""
    read.keys(table, ("design", "value", "tolerance", "weight"), prefix,
              required=("design", "value"))
    if vehicle is None:
        read.fail(f"{prefix}.design", "a design target needs vehicle = \"FILE.toml\" in the study")
    with_candidate = with_corner(vehicle, axle, corner)
    names = sorted(design_outputs(with_candidate))
    name = read.choice(table, "design", names, prefix, what="design output")
    if name not in exact_outputs(with_candidate, axle):
        read.fail(f"{prefix}.design", f"{name} has no exact derivative for this vehicle "
                  "(bushings' compliance steer, or struts on the corner's motion ratio): "
                  "not a study target")
    value = read.number(table, "value", prefix)
    tolerance = read.positive(table, "tolerance", prefix, required=False) or 1.0
    weight = read.positive(table, "weight", prefix, required=False) or 1.0
    return TargetCurve(name, (0.0, 0.0), np.array([value]), np.array([0]), tolerance, weight,
                       kind="design")
