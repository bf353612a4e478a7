"""Import hardpoints from a Lotus SHARK report or a plain CSV into a hardpoint TOML.

Two sources:

* **Lotus SHARK report** (Lotus Suspension Analysis): the point table, lines
  ``X Y Z POINT ( n ) = name`` (v4) or ``X Y Z POINT:n name`` (v5), in the Lotus
  frame: x rearward, y outboard, z up, origin at the wheel-center height (v4;
  v5 reports may use a vehicle-global origin), plus ``TYRE ROLLING RADIUS``,
  ``WHEELBASE`` and the ``FRONT/REAR SUSPENSION`` and ``TYPE`` lines.
* **CSV**: ``name,x,y,z`` rows, names either suspkit names (spec section 2) or
  the SHARK point names, in the ISO frame (default) or the Lotus frame.

The result is the left corner in the ISO 8855 vehicle frame (x forward, y
left, z up, ground at z = 0, x = 0 at the front axle), in mm. The Lotus -> ISO
conversion, with the wheel center W and rolling radius R read from the report:

    x = -(x_L - W_x) + x_axle     (x_axle = 0 front, -wheelbase rear)
    y = sign(W_y) * y_L           (the wheel center lands at +y: left corner)
    z =  z_L - W_z + R            (ground plane at z = 0)

which for a v4 report (W_x = W_z = 0) is x = -x_L, y = y_L, z = z_L + R. Each
import states the conversion it applied, with numbers, in the TOML header and
in ``notes``.
"""

from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from suspkit.errors import SuspkitInputError
from suspkit.files import read_text
from suspkit.hardpoints import (
    SUSPENSION_TYPES,
    UNIT_TO_MM,
    corner_from_dict,
)
from suspkit.toml_writer import format_hardpoint_toml

# SHARK point name (lower case, single spaces) -> suspkit name. "wheel_center" and
# "wheel_spindle" define the wheel, not hardpoints.
SHARK_POINT_NAMES = {
    "lower wishbone front pivot": "lca_front",
    "lower wishbone rear pivot": "lca_rear",
    "lower wishbone outer ball joint": "lca_outer",
    "upper wishbone front pivot": "uca_front",
    "upper wishbone rear pivot": "uca_rear",
    "upper wishbone outer ball joint": "uca_outer",
    "outer track rod ball joint": "tie_rod_outer",
    "inner track rod ball joint": "tie_rod_inner",
    "damper wishbone end": "damper_outer",
    "damper body end": "damper_inner",
    "upper spring pivot point": "spring_inner",
    "lower spring pivot point": "spring_outer",
    "push rod wishbone end": "rod_outer",
    "push rod rocker end": "rod_inner",
    "damper to body point": "spring_inner",
    "damper to rocker point": "spring_outer",
    "rocker axis 1st point": "rocker_pivot",
    "rocker axis 2nd point": "rocker_axis",
    "wheel spindle point": "wheel_spindle",
    "wheel centre point": "wheel_center",
}
# Report points with no suspkit equivalent: skipped silently (listed in notes).
SHARK_IGNORED = re.compile(
    r"^(part \d+ c of g|.*c of g|inboard cv cent(er|re)|inner cv axis point|"
    r"outer axle joint|inner axle joint|roll bar.*|drop link.*)$")
WHEEL_NAMES = ("wheel_center", "wheel_spindle")
#: Largest coordinate magnitude a CSV row may give (100 m): beyond it no corner, and
#: the linkage arithmetic would overflow.
MAX_CSV_COORDINATE_MM = 1e5
CSV_ALIASES = {"wheel_centre": "wheel_center", "spindle": "wheel_spindle",
               "wheel_spindle_point": "wheel_spindle"}

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_XYZ = rf"^\s*({_NUM})\s+({_NUM})\s+({_NUM})\s+POINT"
_POINT_V4 = re.compile(_XYZ + r"\s*\(\s*(\d+)\s*\)\s*=\s*(.*?)\s*$", re.IGNORECASE)
_POINT_V5 = re.compile(_XYZ + r"\s*:\s*(\d+)\s*(.*?)\s*$", re.IGNORECASE)
_SECTION = re.compile(r"^\s*(FRONT|REAR)\s+SUSPENSION\s+FILENAME\s*:\s*(.*?)\s*$", re.IGNORECASE)
_TYPE = re.compile(r"^\s*TYPE\s+(\d+)\s+(.*?)\s*$", re.IGNORECASE)
_UNITS = re.compile(r"^\s*\((mm|in)\)\s+\((mm|in)\)\s+\((mm|in)\)\s*$", re.IGNORECASE)
_SCALAR = r"\s*\((mm|in)\)\s*:\s*(" + _NUM + r")"
_ROLLING_RADIUS = re.compile(r"TYRE\s+ROLLING\s+RADIUS" + _SCALAR, re.IGNORECASE)
_WHEELBASE = re.compile(r"^\s*WHEELBASE" + _SCALAR, re.IGNORECASE)


@dataclass
class ImportedCorner:
    """A converted left corner: ``data`` is the hardpoint table in the TOML
    schema (mm, ISO frame); ``conversion`` states the frame conversion applied;
    ``notes`` what was inferred or skipped."""

    data: dict
    source: str
    conversion: str
    notes: list[str] = field(default_factory=list)

    def to_toml(self) -> str:
        """The hardpoint TOML text, with a header comment saying where it came from."""
        return format_hardpoint_toml(self.data, header=[
            f"Imported by `suspkit import` from {self.source}.",
            f"Frame conversion: {self.conversion}",
            *self.notes,
        ])


# -- SHARK -------------------------------------------------------------------

@dataclass
class _SharkSection:
    axle: str | None = None
    filename: str = ""
    type_text: str = ""
    units: str = "mm"
    points: list[tuple[int, str, np.ndarray]] = field(default_factory=list)


def is_shark_report(text: str) -> bool:
    """True when ``text`` holds at least one SHARK point-table line."""
    return any(_POINT_V4.match(line) or _POINT_V5.match(line) for line in text.splitlines())


def import_shark(text: str, *, source: str = "<shark>", axle: str | None = None,
                 x_offset_mm: float | None = None, name: str | None = None) -> ImportedCorner:
    """Convert a SHARK report's point table to the ISO left corner (see module doc).

    ``axle`` picks "front" or "rear" when the report holds both suspensions.
    ``x_offset_mm`` is the ISO x of the wheel center (default 0 for a front
    suspension, -WHEELBASE for a rear one).
    """

    def fail(message: str, key: str | None = None):
        raise SuspkitInputError(message, source=source, key=key)

    sections = _shark_sections(text)
    section = _pick_section(sections, axle, fail)
    scalars = _shark_scalars(text)
    named, notes, unknown = _map_shark_points(section, fail)
    if "wheel_center" not in named:
        fail("no 'Wheel centre point' in the point table", "Wheel centre point")
    if scalars.get("rolling_radius_mm") is None:
        fail("no 'TYRE ROLLING RADIUS (mm): value' line: the ground height is unknown",
             "TYRE ROLLING RADIUS")
    radius_mm = scalars["rolling_radius_mm"]
    if not radius_mm > 0.0:
        fail(f"must be > 0, got {radius_mm}", "TYRE ROLLING RADIUS")
    rear = section.axle == "rear"
    if x_offset_mm is None:
        wheelbase = scalars.get("wheelbase_mm")
        if rear and wheelbase is None:
            notes.append("Rear suspension without WHEELBASE in the report: wheel center put "
                         "at x = 0; set the axle position with --x-offset.")
        x_offset_mm = -wheelbase if rear and wheelbase is not None else 0.0

    center = named["wheel_center"]
    transform, conversion = _lotus_to_iso(center, radius_mm, x_offset_mm, fail)
    points = {k: transform(v) for k, v in named.items()}
    kind, attach, inferred = _infer_type_and_attach(points, section.type_text)
    notes += inferred
    what = f"Lotus SHARK report, {section.axle or 'unnamed'} suspension"
    if section.type_text:
        what += f" (TYPE {section.type_text})"
    data = _corner_table(
        points, kind=kind, attach=attach, radius_mm=radius_mm, steered=not rear,
        name=name or Path(section.filename).stem or Path(source).stem, notes=notes,
        fail=fail, spindle_key="Wheel spindle point")
    conversion = f"{what}; {conversion}"
    data["notes"] = conversion
    try:
        _validate(data, source)
    except SuspkitInputError as err:
        if not unknown:
            raise
        raise SuspkitInputError(
            f"{err} (the report's unrecognised points: {', '.join(unknown)}; "
            "convert such a corner through a CSV with suspkit point names)") from None
    return ImportedCorner(data=data, source=source, conversion=conversion, notes=notes)


def _shark_sections(text: str) -> list[_SharkSection]:
    sections = [_SharkSection()]
    for line in text.splitlines():
        if m := _SECTION.match(line):
            sections.append(_SharkSection(axle=m.group(1).lower(), filename=m.group(2)))
        elif (m := _TYPE.match(line)) and not sections[-1].type_text:
            sections[-1].type_text = f"{m.group(1)} {m.group(2)}"
        elif m := _UNITS.match(line):
            sections[-1].units = m.group(1).lower()
        elif m := (_POINT_V4.match(line) or _POINT_V5.match(line)):
            xyz = np.array([float(m.group(i)) for i in (1, 2, 3)])
            sections[-1].points.append((int(m.group(4)), m.group(5), xyz))
    return [s for s in sections if s.points]


def _pick_section(sections, axle, fail) -> _SharkSection:
    if not sections:
        fail("no SHARK point-table lines ('X Y Z POINT ( n ) = name') found")
    if axle is not None:
        chosen = [s for s in sections if s.axle == axle]
        if not chosen:
            found = ", ".join(s.axle or "unnamed" for s in sections)
            fail(f"no {axle} suspension in the report (found: {found})", "--axle")
        sections = chosen
    if len(sections) > 1:
        found = ", ".join(s.axle or "unnamed" for s in sections)
        fail(f"the report holds {len(sections)} suspensions ({found}): choose one with --axle")
    return sections[0]


def _shark_scalars(text: str) -> dict[str, float]:
    out: dict[str, float] = {}
    for line in text.splitlines():
        for key, pattern in (("rolling_radius_mm", _ROLLING_RADIUS),
                             ("wheelbase_mm", _WHEELBASE)):
            if key not in out and (m := pattern.search(line)):
                out[key] = float(m.group(2)) * UNIT_TO_MM[m.group(1).lower()]
    return out


def _map_shark_points(section: _SharkSection, fail):
    """Report points -> suspkit names (mm, Lotus frame); notes; unrecognised names."""
    scale = UNIT_TO_MM[section.units]
    named: dict[str, np.ndarray] = {}
    skipped, unknown = [], []
    for number, label, xyz in section.points:
        key = " ".join(label.lower().split())
        if not key:
            continue
        ours = SHARK_POINT_NAMES.get(key)
        if ours is None:
            (skipped if SHARK_IGNORED.match(key) else unknown).append(f"{number} {label!r}")
            continue
        value = xyz * scale
        if ours in named and not np.allclose(named[ours], value):
            fail(f"point {number} {label!r} gives {ours} a second, different position", label)
        named[ours] = value
    notes = []
    if skipped:
        notes.append("Skipped (no suspkit equivalent): " + ", ".join(skipped) + ".")
    if unknown:
        notes.append("Not recognised: " + ", ".join(unknown) + ".")
    return named, notes, unknown


def _lotus_to_iso(center_lotus: np.ndarray, radius_mm: float, x_axle_mm: float, fail):
    """The Lotus -> ISO point map for this wheel center, and the sentence stating it."""
    wx, wy, wz = (float(v) for v in center_lotus)
    if wy == 0.0:
        fail("on the centerline (y = 0): cannot tell the side", "Wheel centre point")
    y_sign = 1.0 if wy > 0 else -1.0

    def transform(p: np.ndarray) -> np.ndarray:
        return np.array([-(p[0] - wx) + x_axle_mm, y_sign * p[1], p[2] - wz + radius_mm])

    def term(value: float) -> str:
        return "" if value == 0 else f" {'-' if value > 0 else '+'} {abs(value):g}"

    x_part = f"x = -(x_L{term(wx)})" if wx else "x = -x_L"
    if x_axle_mm:
        x_part += f" {'+' if x_axle_mm > 0 else '-'} {abs(x_axle_mm):g}"
    z_part = f"z = z_L{term(wz)} + {radius_mm:g}"
    y_part = "y = y_L" if y_sign > 0 else "y = -y_L"
    sentence = (f"Lotus frame (x rearward, y outboard, z up from the wheel-center height) -> "
                f"ISO 8855 left corner (x forward, y left, z up from the ground) in mm: "
                f"{x_part}, {y_part}, {z_part} (tire rolling radius {radius_mm:g} mm).")
    return transform, sentence


# -- CSV ---------------------------------------------------------------------

def import_csv(text: str, *, source: str = "<csv>", frame: str = "iso", units: str = "mm",
               radius_mm: float | None = None, kind: str | None = None,
               x_offset_mm: float = 0.0, steered: bool = True,
               name: str | None = None) -> ImportedCorner:
    """Convert ``name,x,y,z`` rows (suspkit or SHARK point names, plus
    ``wheel_center`` and optionally ``wheel_spindle``) to the ISO left corner.

    ``frame`` "iso": rows are already ISO (a corner given at y < 0 is mirrored
    to the left); ``radius_mm`` defaults to the wheel center's z (ground at
    z = 0). ``frame`` "lotus": rows are in the Lotus frame and ``radius_mm``
    (the tire rolling radius) is required. ``units``: mm, m or in.
    """

    def fail(message: str, key: str | None = None):
        raise SuspkitInputError(message, source=source, key=key)

    if frame not in ("iso", "lotus"):
        fail(f"unknown frame {frame!r} (iso or lotus)", "--frame")
    if units not in UNIT_TO_MM:
        fail(f"unknown units {units!r} (one of mm, m, in)", "--units")
    if kind is not None and kind not in SUSPENSION_TYPES:
        fail(f"unknown suspension type {kind!r} (one of {', '.join(SUSPENSION_TYPES)})",
             "--type")
    named = _read_csv_points(text, UNIT_TO_MM[units], fail)
    if "wheel_center" not in named:
        fail("no wheel_center row (the wheel center fixes the wheel and the frame)",
             "wheel_center")
    notes: list[str] = []
    if frame == "lotus":
        if radius_mm is None:
            fail("a Lotus-frame CSV needs the tire rolling radius (--radius MM)", "--radius")
        transform, conversion = _lotus_to_iso(named["wheel_center"], radius_mm, x_offset_mm,
                                              fail)
        points = {k: transform(v) for k, v in named.items()}
        conversion = f"CSV in the Lotus frame ({units}); {conversion}"
    else:
        if x_offset_mm:
            fail("applies to Lotus-frame input only (an ISO CSV keeps its own x)", "--x-offset")
        points = dict(named)
        flip = points["wheel_center"][1] < 0
        if flip:
            points = {k: v * np.array([1.0, -1.0, 1.0]) for k, v in points.items()}
        conversion = (f"CSV in the ISO 8855 frame ({units} -> mm): "
                      + ("right corner mirrored to the left, y = -y_csv."
                         if flip else "no axis change."))
        if radius_mm is None:
            radius_mm = float(points["wheel_center"][2])
            notes.append(f"Wheel radius taken as the wheel center's height, {radius_mm:g} mm "
                         "(ground at z = 0).")
    kind_found, attach, inferred = _infer_type_and_attach(points, "", kind)
    notes += inferred
    data = _corner_table(points, kind=kind_found, attach=attach, radius_mm=radius_mm,
                         steered=steered, name=name or Path(source).stem, notes=notes,
                         fail=fail, spindle_key="wheel_spindle")
    data["notes"] = conversion
    _validate(data, source)
    return ImportedCorner(data=data, source=source, conversion=conversion, notes=notes)


#: A coordinate as the CSV format writes it: a plain decimal number, optionally with
#: an exponent (no thousands separators, underscores, hex, nan or inf).
_CSV_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")


def _read_csv_points(text: str, scale: float, fail) -> dict[str, np.ndarray]:
    """``name,x,y,z`` rows -> points (mm). Every row that is not blank or a ``#``
    comment has exactly four fields and three plain numbers; the first row may be
    a header of four non-numeric fields."""
    known = set().union(*(_known(t) for t in SUSPENSION_TYPES.values()), WHEEL_NAMES)
    named: dict[str, np.ndarray] = {}
    try:
        rows = list(csv.reader(io.StringIO(text)))
    except csv.Error as err:
        fail(f"not a name,x,y,z CSV ({err})")
    for line_no, row in enumerate(rows, start=1):
        cells = [c.strip() for c in row]
        if not cells or not any(cells) or cells[0].startswith("#"):
            continue
        if len(cells) != 4:
            hint = " (a thousands separator or an extra column?)" if len(cells) > 4 else ""
            fail(f"line {line_no}: expected name,x,y,z, got {len(cells)} field(s){hint}")
        label, numbers = cells[0], cells[1:]
        if line_no == 1 and not any(_CSV_NUMBER.fullmatch(c) for c in numbers):
            continue  # a header row such as "name,x,y,z"
        bad = [c for c in numbers if not _CSV_NUMBER.fullmatch(c)]
        if bad:
            kind = "finite" if any(c.lower().lstrip("+-") in ("nan", "inf", "infinity")
                                   for c in bad) else "plain decimal"
            fail(f"line {line_no}: coordinates must be {kind} numbers, got {bad[0]!r}", label)
        xyz = np.array([float(c) for c in numbers]) * scale
        if not np.isfinite(xyz).all() or np.abs(xyz).max() > MAX_CSV_COORDINATE_MM:
            fail(f"line {line_no}: coordinates must be finite and within "
                 f"{MAX_CSV_COORDINATE_MM:g} mm, got {numbers}", label)
        key = label.lower().replace(" ", "_")
        key = CSV_ALIASES.get(key, key)
        key = SHARK_POINT_NAMES.get(" ".join(label.lower().split()), key)
        if key not in known:
            fail(f"line {line_no}: unknown point name (use suspkit names such as lca_front, "
                 "or Lotus SHARK names)", label)
        if key in named:
            fail(f"line {line_no}: point given twice", label)
        named[key] = xyz
    return named


# -- shared ------------------------------------------------------------------

def _known(template) -> set[str]:
    """Every hardpoint name a template takes."""
    return set(template.required_points) | set(template.optional_points)


def _infer_type(points: dict[str, np.ndarray], text: str) -> tuple[str, list[str]]:
    """The template the points fit: every required point given and no point it
    does not take; among several, the one whose words the SHARK TYPE ``text``
    holds, else the one whose ``import_rule`` the points meet. Where none fits,
    the one with the most required points given, the first in the table among
    equals (its validation then names the missing one). Damper ends stand for
    missing spring ends (the table takes the spring on the damper axis)."""
    given = set(points) - set(WHEEL_NAMES)
    given |= {f"spring_{end}" for end in ("inner", "outer") if f"damper_{end}" in given}
    fits = [t for t in SUSPENSION_TYPES.values()
            if set(t.required_points) <= given and given <= _known(t)]
    if len(fits) > 1:
        named = [t for t in fits if t.import_rule is not None and t.import_rule[3] in text]
        if named:
            return named[-1].name, []
        for t in fits:
            above, how, below, _, note = t.import_rule or (None, None, None, None, None)
            if above is not None and (points[above][2] > points[below][2]) == (how == "above"):
                return t.name, [note]
    if fits:
        return fits[0].name, []
    best = max(SUSPENSION_TYPES.values(), key=lambda t: len(set(t.required_points) & given))
    return best.name, []


def _infer_type_and_attach(points: dict[str, np.ndarray], type_text: str,
                           kind: str | None = None) -> tuple[str, dict[str, str], list[str]]:
    """Suspension type and ``[attach]`` bodies from the points present, with the
    SHARK TYPE text ("damper to upper wishbone", "pull rod") taking precedence:
    the template's ``import_rule`` and ``import_nearest`` (an end put on the
    nearest of its bodies, or on the one the text names)."""
    text = type_text.lower()
    notes: list[str] = []
    if kind is None:
        kind, notes = _infer_type(points, text)
    template = SUSPENSION_TYPES[kind]
    attach: dict[str, str] = {}
    for end, bodies, also, note, words in template.import_nearest:
        triangles = {body: tuple(dict.fromkeys(p for seg in template.body_members[body]
                                               for p in seg)) for body in bodies}
        if end not in points or not all(p in points for tri in triangles.values()
                                        for p in tri):
            continue
        said = [body for body in bodies if words.get(body, "\0") in text]
        if said:
            body = said[-1]
        else:
            body = min(bodies, key=lambda b: _triangle_distance(
                points[end], *(points[p] for p in triangles[b])))
            notes.append(note.format(body=body))
        for key in (end, *also):
            attach[key] = body
    return kind, attach, notes


def _triangle_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> float:
    """Distance from p to the filled triangle abc (mm)."""
    normal = np.cross(b - a, c - a)
    area2 = np.linalg.norm(normal)
    if area2 > 0:
        n = normal / area2
        q = p - np.dot(p - a, n) * n
        w_b = np.dot(np.cross(q - a, c - a), n) / -area2
        w_c = np.dot(np.cross(b - a, q - a), n) / area2
        if w_b >= 0 and w_c >= 0 and w_b + w_c <= 1:
            return float(np.linalg.norm(p - q))
    return min(_segment_distance(p, u, v) for u, v in ((a, b), (b, c), (c, a)))


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    t = np.clip(np.dot(p - a, ab) / max(np.dot(ab, ab), 1e-300), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + t * ab)))


def _corner_table(points: dict[str, np.ndarray], *, kind: str, attach: dict[str, str],
                  radius_mm: float, steered: bool, name: str, notes: list[str],
                  fail, spindle_key: str) -> dict:
    """The hardpoint TOML table (spec section 2, mm) from ISO points; ``fail`` raises
    the importer's error, ``spindle_key`` is the spindle point's name in the input."""
    center = points["wheel_center"]
    camber_deg = toe_deg = 0.0
    if "wheel_spindle" in points:
        axis = center - points["wheel_spindle"]
        length = float(np.linalg.norm(axis))
        if length < 1.0:
            fail(f"{length:.3g} mm from the wheel center: the spin axis is undefined",
                 spindle_key)
        if axis[1] < 0.5 * length:       # more than 60 deg off the outboard y axis
            fail("must lie inboard of the wheel center on the spin axis (it is "
                 f"{-axis[1]:+.1f} mm outboard of it, {length:.1f} mm away)", spindle_key)
        axis = axis / length
        camber_deg = -math.degrees(math.asin(float(np.clip(axis[2], -1.0, 1.0))))
        toe_deg = math.degrees(math.atan2(axis[0], axis[1]))
    else:
        notes.append("No wheel spindle point: static camber and toe set to 0.")
    for end in ("inner", "outer"):
        if f"spring_{end}" in SUSPENSION_TYPES[kind].required_points:
            if f"spring_{end}" not in points and f"damper_{end}" in points:
                points[f"spring_{end}"] = points[f"damper_{end}"]
                if end == "outer":
                    notes.append("No spring points: the spring taken on the damper axis.")
    allowed = _known(SUSPENSION_TYPES[kind])
    hardpoints = {k: _rounded(v) for k, v in points.items() if k in allowed}
    data = {
        "name": name,
        "type": kind,
        "units": "mm",
        "steered": steered,
        "wheel": {
            "center": _rounded(center),
            "radius": round(float(radius_mm), 6),
            "static_camber_deg": round(camber_deg, 6) + 0.0,
            "static_toe_deg": round(toe_deg, 6) + 0.0,
        },
        "points": hardpoints,
    }
    if attach:
        data["attach"] = attach
    return data


def _rounded(v: np.ndarray) -> list[float]:
    return [round(float(c), 6) + 0.0 for c in v]


def _validate(data: dict, source: str) -> None:
    """Run the hardpoint validation so a broken import fails here, naming the source."""
    corner_from_dict(data, source=source)


#: Options of one input kind, with the values that mean "not given".
CSV_ONLY_OPTIONS = {"frame": "iso", "units": "mm", "kind": None, "steered": True,
                    "radius_mm": None}
SHARK_ONLY_OPTIONS = {"axle": None}


def _refuse_options(options: dict, only: dict, kind: str, path: Path) -> None:
    """An option that the other input kind takes is an error, not silently ignored."""
    for key, unset in only.items():
        if key in options and options[key] != unset:
            raise SuspkitInputError(f"applies to {kind} input only (this file is not one)",
                                    source=str(path), key=key)


def import_file(path: str | Path, *, source_format: str | None = None,
                **options) -> ImportedCorner:
    """Read ``path`` and import it as a SHARK report or a CSV (``source_format``
    "shark" | "csv"; detected from the content when None). ``options`` go to
    :func:`import_shark` or :func:`import_csv`."""
    path = Path(path)
    text = read_text(path, expected="a SHARK report or CSV", errors="replace")
    if source_format is None:
        source_format = "shark" if is_shark_report(text) else "csv"
    if source_format == "shark":
        _refuse_options(options, CSV_ONLY_OPTIONS, "CSV", path)
        shark_options = {k: options[k] for k in ("axle", "x_offset_mm", "name") if k in options}
        return import_shark(text, source=str(path), **shark_options)
    if source_format == "csv":
        _refuse_options(options, SHARK_ONLY_OPTIONS, "SHARK", path)
        csv_options = {k: v for k, v in options.items() if k not in SHARK_ONLY_OPTIONS}
        return import_csv(text, source=str(path), **csv_options)
    raise SuspkitInputError(f"unknown source format {source_format!r} (shark or csv)",
                            key="--from")
