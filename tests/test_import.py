"""``suspkit import``: Lotus SHARK point tables and CSVs -> hardpoint TOML.

The SHARK reports here are written by the test in the two layouts Lotus
Suspension Analysis prints (v4: ``X Y Z POINT ( n ) = name`` with the origin at
the wheel-center height; v5: ``X Y Z POINT:n name`` in a vehicle-global frame),
with the SHARK template point names, from the shipped corners converted into
the Lotus frame (x rearward, y outboard, z up). Importing must give the
shipped corner back, and its solved kinematics.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from cli_run import run_cli
from hypothesis import given, settings
from hypothesis import strategies as st

from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import Corner, corner_from_dict, load_corner
from suspkit.importers import import_csv, import_file, import_shark
from suspkit.sweep import design_point

ROOT = Path(__file__).resolve().parent.parent
FRONT = ROOT / "hardpoints" / "ecoprt_front.toml"
REAR = ROOT / "hardpoints" / "ecoprt_rear.toml"
PUSHROD = ROOT / "hardpoints" / "pushrod_fsae.toml"

# SHARK template point names (Lotus Suspension Analysis "Double Wishbone" and
# push-rod "Double Wishbone, pushrod" templates), suspkit name -> SHARK name.
DOUBLE_WISHBONE = {
    "lca_front": "Lower wishbone front pivot", "lca_rear": "Lower wishbone rear pivot",
    "lca_outer": "Lower wishbone outer ball joint", "uca_front": "Upper wishbone front pivot",
    "uca_rear": "Upper wishbone rear pivot", "uca_outer": "Upper wishbone outer ball joint",
    "damper_outer": "Damper wishbone end", "damper_inner": "Damper body end",
    "tie_rod_outer": "Outer track rod ball joint", "tie_rod_inner": "Inner track rod ball joint",
    "spring_inner": "Upper spring pivot point", "spring_outer": "Lower spring pivot point",
}
PUSH_ROD = {
    **{k: v for k, v in DOUBLE_WISHBONE.items() if not k.startswith(("spring", "damper"))},
    "rod_outer": "Push rod wishbone end", "rod_inner": "Push rod rocker end",
    "spring_inner": "Damper to body point", "spring_outer": "Damper to rocker point",
    "rocker_pivot": "Rocker axis 1st point", "rocker_axis": "Rocker axis 2nd point",
}


def lotus_points(corner: Corner, *, wheel_lotus=(0.0, None, 0.0), y_sign=1.0,
                 x_axle=0.0) -> dict[str, np.ndarray]:
    """The corner's points and wheel in a Lotus frame whose wheel center is at
    ``wheel_lotus`` (y None: the ISO y times ``y_sign``)."""
    wx, _, wz = wheel_lotus
    radius = corner.wheel_radius_mm

    def to_lotus(p):
        return np.array([-(p[0] - x_axle) + wx, y_sign * p[1], p[2] - radius + wz])

    points = {k: to_lotus(v) for k, v in corner.points.items()}
    points["wheel_center"] = to_lotus(corner.wheel_center_mm)
    points["wheel_spindle"] = to_lotus(corner.wheel_center_mm - 30.0 * corner.spin_axis_design())
    return points


def shark_report(corner: Corner, names: dict[str, str], *, version: int = 4, axle: str = "FRONT",
                 type_line: str = "TYPE 1 Double Wishbone, damper to lower wishbone",
                 wheelbase: float | None = None, **frame) -> str:
    points = lotus_points(corner, **frame)
    names = {**names, "wheel_spindle": "Wheel spindle point",
             "wheel_center": "Wheel centre point"}
    lines = ["*" * 60, f"LOTUS SUSPENSION ANALYSIS v{version}.0", "*" * 60,
             f"{axle} SUSPENSION FILENAME: corner.shk", type_line, "X Y Z", "(mm) (mm) (mm)"]
    for n, (ours, label) in enumerate(names.items(), start=1):
        if ours not in points:
            continue
        x, y, z = points[ours]
        tag = f"POINT ( {n} ) = {label}" if version == 4 else f"POINT:{n} {label}"
        lines.append(f"{x:.6f} {y:.6f} {z:.6f} {tag}")
    tag = "POINT ( 30 ) = Part 1 C of G" if version == 4 else "POINT:30 Part 1 C of G"
    lines += [f"0.00 0.00 0.00 {tag}", "STATIC VALUES", "CAMBER ANGLE (deg): 0.00",
              "GENERAL DATA VALUES", f"TYRE ROLLING RADIUS (mm): {corner.wheel_radius_mm:.2f}"]
    if wheelbase is not None:
        lines.append(f"WHEELBASE (mm): {wheelbase:.2f}")
    return "\n".join(lines) + "\n"


def assert_same_corner(imported: dict, original: Corner, *, skip=()) -> Corner:
    corner = corner_from_dict(imported, source="imported")
    assert corner.type == original.type and corner.steered == original.steered
    np.testing.assert_allclose(corner.wheel_center_mm, original.wheel_center_mm, atol=1e-6)
    assert corner.wheel_radius_mm == pytest.approx(original.wheel_radius_mm, abs=1e-9)
    assert corner.static_camber_deg == pytest.approx(original.static_camber_deg, abs=1e-5)
    assert corner.static_toe_deg == pytest.approx(original.static_toe_deg, abs=1e-5)
    expected = {k: v for k, v in original.points.items() if k not in skip}
    assert set(corner.points) == set(expected)
    for key, value in expected.items():
        np.testing.assert_allclose(corner.points[key], value, atol=1e-6, err_msg=key)
    assert {k: v for k, v in corner.attach.items() if k in corner.points} == \
        {k: v for k, v in original.attach.items() if k in expected}
    return corner


def test_shark_v4_report_gives_the_shipped_corner_and_its_kinematics():
    original = load_corner(FRONT)
    text = shark_report(original, DOUBLE_WISHBONE)
    imported = import_shark(text, source="report.txt")
    assert imported.conversion.endswith(
        "x = -x_L, y = y_L, z = z_L + 207.01 (tire rolling radius 207.01 mm).")
    assert "front suspension (TYPE 1 Double Wishbone, damper to lower wishbone)" in \
        imported.conversion
    assert "Skipped (no suspkit equivalent): 30 'Part 1 C of G'." in imported.notes
    corner = assert_same_corner(tomllib.loads(imported.to_toml()), original)
    ours, theirs = design_point(corner), design_point(original)
    for key in ("roll_center_height_mm", "kpi_deg", "caster_deg", "spring_motion_ratio"):
        assert ours[key] == pytest.approx(theirs[key], abs=1e-9), key


def test_shark_v5_global_frame_rear_suspension_by_hand():
    """v5 layout, vehicle-global origin, left corner at negative y, rear axle."""
    original = load_corner(REAR)
    text = shark_report(original, DOUBLE_WISHBONE, version=5, axle="REAR", wheelbase=1778.0,
                        wheel_lotus=(2500.0, None, 300.0), y_sign=-1.0, x_axle=-1778.0)
    # ISO lca_outer (-1778, 266.59, 132.01) in that frame:
    # x = -(-1778 + 1778) + 2500, y = -266.59, z = 132.01 - 207.01 + 300
    assert "2500.000000 -266.590000 225.000000 POINT:3 Lower wishbone outer ball joint" in text
    imported = import_shark(text, source="rear.txt")
    assert "x = -(x_L - 2500) - 1778, y = -y_L, z = z_L - 300 + 207.01" in imported.conversion
    assert imported.data["steered"] is False
    np.testing.assert_allclose(imported.data["points"]["lca_outer"], [-1778.0, 266.59, 132.01],
                               atol=1e-9)
    assert_same_corner(imported.data, original)


def test_shark_pushrod_template_with_static_camber_and_toe():
    original = load_corner(PUSHROD)
    text = shark_report(original, PUSH_ROD, type_line="TYPE 3 Double Wishbone, pushrod")
    imported = import_shark(text)
    assert imported.data["type"] == "pushrod"
    assert_same_corner(imported.data, original,
                       skip=("arb_link_outer", "arb_link_inner", "arb_pivot"))
    assert imported.data["wheel"]["static_camber_deg"] == pytest.approx(-1.5, abs=1e-5)
    assert imported.data["wheel"]["static_toe_deg"] == pytest.approx(-0.2, abs=1e-5)


def test_damper_on_the_upper_wishbone_from_the_type_line_and_from_geometry():
    original = load_corner(FRONT)
    text = shark_report(original, DOUBLE_WISHBONE,
                        type_line="TYPE 6 Double Wishbone, damper to upper wishbone")
    assert import_shark(text).data["attach"] == {"spring_outer": "uca", "damper_outer": "uca"}
    untyped = shark_report(original, DOUBLE_WISHBONE, type_line="")
    imported = import_shark(untyped)
    assert imported.data["attach"]["spring_outer"] == "lca"      # 15 mm from the lower arm
    assert "Spring/damper lower end put on the lca (nearest arm)." in imported.notes


def test_shark_report_errors():
    original = load_corner(FRONT)
    text = shark_report(original, DOUBLE_WISHBONE)
    no_radius = "\n".join(l for l in text.splitlines() if "ROLLING" not in l)
    with pytest.raises(SuspkitInputError,
                       match="^r.txt: TYRE ROLLING RADIUS: no 'TYRE ROLLING RADIUS"):
        import_shark(no_radius, source="r.txt")
    both = text + text.replace("FRONT SUSPENSION", "REAR SUSPENSION")
    with pytest.raises(SuspkitInputError, match=r"holds 2 suspensions \(front, rear\): choose"):
        import_shark(both)
    assert import_shark(both, axle="rear").data["steered"] is False
    missing = "\n".join(l for l in text.splitlines() if "Upper wishbone rear" not in l)
    unknown = missing.replace("Upper wishbone front pivot", "Upper link front pivot")
    with pytest.raises(SuspkitInputError, match=r"points.uca_front: missing point .*"
                                                r"unrecognised points: 4 'Upper link front pivot'"):
        import_shark(unknown)
    with pytest.raises(SuspkitInputError, match="no SHARK point-table lines"):
        import_shark("TYRE ROLLING RADIUS (mm): 200\n")


def _csv(points: dict[str, np.ndarray], header: bool = True) -> str:
    rows = ["name,x,y,z"] if header else []
    rows += [f"{k},{float(v[0])!r},{float(v[1])!r},{float(v[2])!r}" for k, v in points.items()]
    return "\n".join(rows) + "\n"


def test_iso_csv_with_suspkit_names_and_a_mirrored_right_corner():
    original = load_corner(FRONT)
    points = {**original.points, "wheel_center": original.wheel_center_mm}
    imported = import_csv(_csv(points), source="front.csv")
    assert imported.conversion == "CSV in the ISO 8855 frame (mm -> mm): no axis change."
    assert "Wheel radius taken as the wheel center's height, 207.01 mm (ground at z = 0)." in \
        imported.notes
    assert_same_corner(imported.data, original)
    right = {k: v * np.array([1.0, -1.0, 1.0]) for k, v in points.items()}
    mirrored = import_csv(_csv(right, header=False), radius_mm=207.01)
    assert "right corner mirrored to the left, y = -y_csv." in mirrored.conversion
    assert_same_corner(mirrored.data, original)


def test_lotus_csv_in_inches_with_shark_names():
    original = load_corner(FRONT)
    lotus = lotus_points(original)
    rows = {DOUBLE_WISHBONE.get(k, k): v / 25.4 for k, v in lotus.items()}
    rows["Wheel centre point"] = rows.pop("wheel_center")
    imported = import_csv(_csv(rows), frame="lotus", units="in", radius_mm=207.01)
    assert imported.conversion.startswith("CSV in the Lotus frame (in); Lotus frame")
    assert_same_corner(imported.data, original)


@settings(max_examples=25, deadline=None)
@given(wx=st.floats(-3000, 3000), wz=st.floats(-500, 500), x_axle=st.floats(-3000, 0),
       y_sign=st.sampled_from([1.0, -1.0]))
def test_lotus_to_iso_inverts_any_lotus_placement(wx, wz, x_axle, y_sign):
    """Wherever the Lotus origin sits and whichever side the report draws, the
    conversion lands the corner at the same ISO place."""
    original = load_corner(FRONT)
    lotus = lotus_points(original, wheel_lotus=(wx, None, wz), y_sign=y_sign, x_axle=x_axle)
    imported = import_csv(_csv(lotus), frame="lotus", radius_mm=207.01, x_offset_mm=x_axle)
    shift = np.array([x_axle, 0.0, 0.0])
    for key, value in original.points.items():
        np.testing.assert_allclose(imported.data["points"][key], value + shift, atol=1e-6)


@pytest.mark.parametrize(("text", "options", "message"), [
    ("lca_front,1,2,3\n", {}, "no wheel_center row"),
    ("wheel_center,0,385,207\nlca_frnt,1,2,3\n", {}, "lca_frnt: line 2: unknown point name"),
    ("wheel_center,0,385,207\nlca_front,1,2\n", {}, "line 2: expected name,x,y,z, got 3"),
    ("wheel_center,0,385,207\nlca_front,1,x,3\n", {}, "lca_front: line 2: coordinates must be"),
    ("wheel_center,0,385,207\nlca_front,1,nan,3\n", {}, "line 2: coordinates must be finite"),
    ("wheel_center,0,385,207\nwheel_center,0,385,207\n", {}, "line 2: point given twice"),
    ("wheel_center,0,385,0\n", {"frame": "lotus"}, "needs the tire rolling radius"),
    ("wheel_center,0,385,207\n", {"frame": "sae"}, "--frame: unknown frame 'sae'"),
    ("wheel_center,0,385,207\n", {"x_offset_mm": 5.0}, "--x-offset: applies to Lotus-frame"),
    ("wheel_center,0,385,207\nlca_front,1,2,3\n", {},
     "points.lca_rear: missing point (required for a double_wishbone corner)"),
])
def test_csv_errors(text, options, message):
    with pytest.raises(SuspkitInputError) as caught:
        import_csv(text, source="c.csv", **options)
    assert message in str(caught.value)


def test_import_command_writes_a_valid_toml_and_states_the_conversion(capsys, tmp_path):
    report = tmp_path / "front.txt"
    report.write_text(shark_report(load_corner(FRONT), DOUBLE_WISHBONE))
    result = run_cli(capsys, "import", report)
    assert result.code == 0, result.output
    target = tmp_path / "front.toml"
    assert result.stdout.splitlines()[0].startswith("frame conversion: Lotus SHARK report")
    assert f"wrote {target} (double_wishbone, 12 points)" in result.stdout
    text = target.read_text()
    assert text.startswith("# Imported by `suspkit import` from")
    assert_same_corner(tomllib.loads(text), load_corner(FRONT))
    assert run_cli(capsys, "validate", target).code == 0

    assert run_cli(capsys, "import", report).code == 0     # its own output: replaced
    target.write_text(text + "# edited by hand\n")
    again = run_cli(capsys, "import", report)
    assert again.code == 2
    assert again.stderr.strip() == (f"error: {target}: exists and suspkit did not write it "
                                    "(or it changed since): pass --force to overwrite, or "
                                    "choose another --out")
    assert run_cli(capsys, "import", report, "--force").code == 0
    shown = run_cli(capsys, "import", report, "--out", "-")
    assert shown.code == 0 and tomllib.loads(shown.stdout)["type"] == "double_wishbone"


def test_import_command_errors_are_one_line(capsys, tmp_path):
    csv_file = tmp_path / "c.csv"
    csv_file.write_text("wheel_center,0,385,207\nlca_frnt,1,2,3\n")
    for args, fragment in (
            ([csv_file], "lca_frnt: line 2: unknown point name"),
            ([csv_file, "--radius", "-3"], "--radius: expected a positive number in mm"),
            ([csv_file, "--axle", "middle"], "--axle: expected one of front, rear"),
            ([tmp_path / "none.txt"], "none.txt: file not found")):
        result = run_cli(capsys, "import", *args)
        assert result.code == 2 and "Traceback" not in result.output
        assert fragment in result.stderr and result.stderr.count("\n") == 1, result.stderr


def test_detects_the_format_from_the_content(tmp_path):
    report = tmp_path / "report.csv"       # a SHARK report whatever its name
    report.write_text(shark_report(load_corner(FRONT), DOUBLE_WISHBONE))
    assert import_file(report).conversion.startswith("Lotus SHARK report")
    assert math.isclose(import_file(report).data["wheel"]["radius"], 207.01)


def test_options_of_the_other_input_kind_are_refused(tmp_path):
    report = tmp_path / "report.txt"
    report.write_text(shark_report(load_corner(FRONT), DOUBLE_WISHBONE))
    with pytest.raises(SuspkitInputError, match="report.txt: units: applies to CSV input only"):
        import_file(report, units="in")
    table = tmp_path / "points.csv"
    table.write_text("name,x,y,z\n" + "\n".join(
        f"{k},{v[0]},{v[1]},{v[2]}" for k, v in load_corner(FRONT).points.items()
        if not k.startswith("damper")))
    with pytest.raises(SuspkitInputError, match="points.csv: axle: applies to SHARK input only"):
        import_file(table, axle="rear", radius_mm=207.01)
