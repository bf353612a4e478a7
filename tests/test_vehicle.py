"""Vehicle files: the shipped EcoPRT and Ghike & Shim files, SI conversion,
derived masses, kinematics provenance, and bad input."""

import math
import tomllib
from pathlib import Path

import pytest
import tomli_w

from suspkit.design.kinematics import vehicle_kinematics
from suspkit.errors import SuspkitInputError
from suspkit.vehicle import load_vehicle

HARDPOINTS = Path(__file__).resolve().parents[1] / "hardpoints"
ECOPRT = HARDPOINTS / "ecoprt.toml"
GHIKE = HARDPOINTS / "ghike_shim.toml"


def test_ecoprt_masses_and_axle_loads():
    v = load_vehicle(ECOPRT)
    m = v.mass
    assert m.total_kg * 9.81 == pytest.approx(5000.0, rel=1e-6)
    assert v.wheelbase_m == pytest.approx(1.778)
    # W_f = W b / l = 2750 N (seed 002 section 4.3)
    assert m.total_kg * 9.81 * (1 - m.cg_to_front_axle_m / v.wheelbase_m) == pytest.approx(
        2750.0, rel=2e-4)
    assert m.sprung_kg == pytest.approx(509.684 - 70.0)
    # Moments about the ground balance: sprung + unsprung at the wheel centers.
    unsprung_moment = 2 * (10.0 + 25.0) * 0.20701
    assert m.sprung_kg * m.sprung_cg_height_m + unsprung_moment == pytest.approx(
        m.total_kg * 0.62)
    assert m.sprung_kg * m.sprung_cg_to_front_axle_m + 2 * 25.0 * 1.778 == pytest.approx(
        m.total_kg * 0.8)


def test_ecoprt_axles_tires_bars():
    v = load_vehicle(ECOPRT)
    assert v.front.spring_rate_N_per_m == 82171.0 and v.front.wheel_rate_N_per_m is None
    assert v.front.tire.cornering_stiffness_N_per_rad == pytest.approx(math.degrees(803.5))
    assert v.front.tire.magic_formula is None or isinstance(v.front.tire.magic_formula, dict)
    assert v.front.arb.twist_rate_Nm_per_rad == 1625.79
    assert v.front.arb.lever_arm_m == pytest.approx(0.095)
    assert v.rear.drive_share == 1.0 and v.front.brake_share + v.rear.brake_share == 1.0
    assert v.front.corner is not None and v.front.corner.steered
    assert v.cornering.speed_m_per_s == 15.0 and v.cornering.bank_deg == 10.0
    assert v.targets["roll_gradient_method"] == "total_weight"


def test_ecoprt_kinematics_come_from_the_corners():
    v = load_vehicle(ECOPRT)
    kin = vehicle_kinematics(v)["front"]
    assert set(kin.source.values()) == {"kinematics", "file"}   # arb MR is in the file
    assert kin.source["track_m"] == "kinematics"
    assert kin.track_m == pytest.approx(0.7711, abs=1e-4)
    assert kin.roll_center_height_m == pytest.approx(0.0809, abs=0.5e-3)   # ADAMS 80.9 mm
    assert kin.arb_motion_ratio == 0.23 and kin.source["arb_motion_ratio"] == "file"


def test_overrides_replace_kinematics_and_say_so():
    v = load_vehicle(ECOPRT).with_overrides(front={"track_mm": 771.0, "motion_ratio": 0.52})
    kin = vehicle_kinematics(v)["front"]
    assert kin.track_m == 0.771 and kin.source["track_m"] == "file"
    assert kin.motion_ratio == 0.52 and kin.source["motion_ratio"] == "file"
    assert kin.source["roll_center_height_m"] == "kinematics"
    with pytest.raises(SuspkitInputError, match="not a kinematic key"):
        v.with_overrides(front={"track_m": 0.771})


def test_ghike_shim_is_all_file_values():
    v = load_vehicle(GHIKE)
    m = v.mass
    assert m.sprung_kg == 1440.0 and m.total_kg == 1760.0
    assert m.sprung_cg_to_front_axle_m == pytest.approx(1.016)
    # Total CG x: unsprung masses at the axles.
    assert m.cg_to_front_axle_m == pytest.approx((1440 * 1.016 + 160 * 2.54) / 1760)
    assert m.roll_inertia_kgm2 == 900.0 and m.wheel_spin_inertia_kgm2 == 1.0
    kinematics = vehicle_kinematics(v)         # no corner files: nothing to solve
    for axle, rc in (("front", 0.10), ("rear", 0.15)):
        kin = kinematics[axle]
        assert set(kin.source.values()) == {"file"}
        assert kin.track_m == pytest.approx(1.5)
        assert kin.roll_center_height_m == pytest.approx(rc)
        assert kin.damper_motion_ratio == 1.0   # defaults to the spring's without a corner
    assert v.front.wheel_rate_N_per_m == 35000.0 and v.rear.wheel_damping_N_s_per_m == 2000.0


def _ghike_data() -> dict:
    return tomllib.loads(GHIKE.read_text())


def _load(tmp_path: Path, data: dict):
    path = tmp_path / "vehicle.toml"
    path.write_text(tomli_w.dumps(data))
    return load_vehicle(path)


def _edit(data: dict, dotted: str, value) -> dict:
    *parents, last = dotted.split(".")
    table = data
    for key in parents:
        table = table[key]
    if value is None:
        del table[last]
    else:
        table[last] = value
    return data


@pytest.mark.parametrize("dotted, value, message", [
    ("mass", None, "mass: missing \\[mass\\] table"),
    ("mass.sprung_kg", None, "mass.total_kg: missing: give one of total_kg / sprung_kg"),
    ("mass.sprung_kg", -1440.0, "mass.sprung_kg: must be > 0"),
    ("mass.unsprung_front_kg", 0.0, "mass.unsprung_front_kg: must be > 0"),
    ("mass.total_kg", 1760.0, "give only one of total_kg / sprung_kg"),
    ("mass.sprung_cg_to_front_axle_mm", 3000.0, "is not between the axles"),
    ("mass.sprung_cg_height_mm", float("nan"), "must be finite"),
    ("mass.sprung_cg_height_mm", "750", "must be a number"),
    ("wheelbase_mm", -2540.0, "wheelbase_mm: must be > 0"),
    ("front.tire", None, "front.tire: missing \\[front.tire\\] table"),
    ("front.spring_rate_N_per_m", 1.0, "give only one of spring_rate_N_per_m"),
    ("front.wheel_rate_N_per_m", None, "missing: give one of spring_rate_N_per_m"),
    ("front.track_mm", 0.0, "front.track_mm: must be > 0"),
    ("front.toe_link", 1.0, "front.toe_link: unknown key"),
    ("front.corner", "no_such_corner.toml", "front.corner: corner file .* not found"),
    ("front.brake_share", 0.9, "front \\+ rear must be 1"),
    ("rear.brake_share", 1.5, "between 0 and 1"),
    ("front.arb", {"roll_stiffness_Nm_per_rad": 1.0, "twist_rate_Nm_per_rad": 1.0,
                   "lever_arm_mm": 95.0}, "give exactly one of"),
    ("front.arb", {"twist_rate_Nm_per_rad": 1000.0}, "front.arb.lever_arm_mm: missing"),
    ("front.arb", {"diameter_mm": 20.0, "wall_mm": 10.0, "active_length_mm": 600.0,
                   "shear_modulus_GPa": 79.3, "lever_arm_mm": 150.0}, "less than half"),
    ("cornering", {"lateral_acceleration_g": 0.5, "bank_deg": 5.0}, "banked turn needs"),
    ("cornering", {"speed_m_per_s": 20.0}, "cornering.radius_m: missing"),
    ("targets", {"front_roll_stiffness_share": 1.2}, "between 0 and 1"),
    ("targets", {"roll_gradient": 5.0}, "targets.roll_gradient: unknown key"),
])
def test_bad_vehicle_files(tmp_path, dotted, value, message):
    if dotted == "front.brake_share":
        data = _edit(_edit(_ghike_data(), dotted, value), "rear.brake_share", 0.3)
    elif dotted == "mass.sprung_cg_height_mm" and isinstance(value, float):
        (tmp_path / "vehicle.toml").write_text(GHIKE.read_text().replace(
            "sprung_cg_height_mm = 750.0", "sprung_cg_height_mm = nan"))
        with pytest.raises(SuspkitInputError, match=message):
            load_vehicle(tmp_path / "vehicle.toml")
        return
    else:
        data = _edit(_ghike_data(), dotted, value)
    with pytest.raises(SuspkitInputError, match=message) as err:
        _load(tmp_path, data)
    assert "vehicle.toml" in str(err.value)


def test_missing_kinematic_value_without_corner(tmp_path):
    v = _load(tmp_path, _edit(_ghike_data(), "rear.roll_center_height_mm", None))
    with pytest.raises(SuspkitInputError, match="rear: no corner file, so give "
                       "roll_center_height_mm here"):
        _ = vehicle_kinematics(v)["rear"]


def test_invalid_toml_and_missing_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[mass\n")
    with pytest.raises(SuspkitInputError, match="not valid TOML"):
        load_vehicle(bad)
    with pytest.raises(SuspkitInputError, match="file not found"):
        load_vehicle(tmp_path / "absent.toml")


def _fs_car(tmp_path: Path, front_arb: dict) -> Path:
    data = {
        "name": "FS car", "wheelbase_mm": 1530.0,
        "mass": {"total_kg": 280.0, "cg_height_mm": 280.0, "cg_to_front_axle_mm": 800.0,
                 "unsprung_front_kg": 8.0, "unsprung_rear_kg": 9.0},
        "front": {"corner": str(HARDPOINTS / "pushrod_fsae.toml"),
                  "spring_rate_N_per_m": 35000.0, "arb": front_arb,
                  "tire": {"radius_mm": 228.0, "vertical_rate_N_per_m": 100000.0}},
        "rear": {"corner": str(HARDPOINTS / "pullrod_fsae.toml"),
                 "spring_rate_N_per_m": 40000.0,
                 "tire": {"radius_mm": 228.0, "vertical_rate_N_per_m": 100000.0}},
    }
    path = tmp_path / "fs.toml"
    path.write_text(tomli_w.dumps(data))
    return path


def test_arb_lever_and_motion_ratio_come_from_the_corners_arb_points(tmp_path):
    from suspkit.vehicle_design import design

    vehicle = load_vehicle(_fs_car(tmp_path, {"twist_rate_Nm_per_rad": 400.0}))
    bar = vehicle.front.arb
    # pushrod_fsae: arb_link_inner 60 mm ahead of arb_pivot on the bar's axis line
    assert bar.lever_arm_from_corner and bar.lever_arm_m == pytest.approx(0.060)
    front = design(vehicle).front
    mr = vehicle_kinematics(vehicle)["front"].arb_motion_ratio
    track = vehicle_kinematics(vehicle)["front"].track_m
    # seed 002 eq 4.45: K_theta MR^2 t^2 / L^2
    expected = 400.0 * mr**2 * track**2 / 0.060**2
    assert front["roll_stiffness_arb_Nm_per_rad"].value == pytest.approx(expected, rel=1e-12)
    assert front["arb_lever_arm_mm"].source == "kinematics"


def test_arb_lever_given_in_the_file_wins(tmp_path):
    vehicle = load_vehicle(_fs_car(tmp_path, {"twist_rate_Nm_per_rad": 400.0,
                                              "lever_arm_mm": 80.0}))
    assert not vehicle.front.arb.lever_arm_from_corner
    assert vehicle.front.arb.lever_arm_m == pytest.approx(0.080)
