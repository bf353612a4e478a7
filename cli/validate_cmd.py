"""``suspkit validate FILE``: check a hardpoint (corner), axle or vehicle file and print
a summary (rich tables). A corner is also solved at its design point, so a
linkage that cannot assemble or is singular at design fails here."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from suspkit.axle_file import AXLE_TYPES, axle_from_dict, is_axle_file
from suspkit.cli.strict import report as report_warnings
from suspkit.cli.strict import strict_option
from suspkit.fields import field
from suspkit.file_kinds import TRUCK_MODEL, is_truck_table, is_vehicle_table
from suspkit.hardpoints import Corner, corner_from_dict, read_toml
from suspkit.plausibility import corner_warnings, vehicle_warnings
from suspkit.point import DesignPoint

# DesignPoint fields shown, in order (labels, units and digits: suspkit.fields)
DESIGN_ROWS = ("camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_radius_mm",
               "mechanical_trail_mm", "track_mm", "roll_center_height_mm", "fvsa_mm",
               "camber_gain_deg_per_mm", "bump_steer_deg_per_m", "roll_camber_deg_per_deg",
               "roll_steer_deg_per_deg", "spring_motion_ratio", "spring_motion_ratio_lbj",
               "damper_motion_ratio", "arb_motion_ratio")


def register(app: typer.Typer) -> None:
    app.command("validate")(validate)


def validate(file: Path = typer.Argument(..., metavar="FILE",
                                        help="Hardpoint (corner), axle or vehicle TOML file."),
             strict: bool = strict_option()) -> None:
    """Check a hardpoint, axle or vehicle file and print a summary."""
    data = read_toml(file)
    console = Console()
    if is_axle_file(data):                        # a dependent axle (docs/axles.md)
        from suspkit.linkage import backend
        from suspkit.linkage.dependent import axle_roll_values

        axle = axle_from_dict(data, source=str(file))
        backend.expect_states(1)                  # one design state: no compile
        for table in axle_tables(axle, axle_roll_values(axle)):  # solving checks lock / free
            console.print(table)
    elif is_truck_table(data):          # seed 004's truck: its own layout, the one reader
        from suspkit.vehicle import vehicle_from_dict

        vehicle = vehicle_from_dict(data, source=str(file), base_dir=file.parent)
        console.print(truck_table(vehicle.model_params))
    elif is_vehicle_table(data):
        from suspkit.design.kinematics import design_points, vehicle_kinematics
        from suspkit.vehicle import vehicle_from_dict

        vehicle = vehicle_from_dict(data, source=str(file), base_dir=file.parent)
        points = design_points(vehicle)          # the linkage solver, once
        report_warnings(vehicle_warnings(vehicle, points), strict)
        kinematics = vehicle_kinematics(vehicle, points)
        for table in vehicle_tables(vehicle, kinematics):
            console.print(table)
        missing = [f"mass.{k}" for k in ("roll_inertia_kgm2", "pitch_inertia_kgm2",
                                         "yaw_inertia_kgm2") if getattr(vehicle.mass, k) is None]
        if missing:
            console.print(f"note: no {', '.join(missing)}: `suspkit design` runs, "
                          "`suspkit simulate` needs them", highlight=False, markup=False)
    else:
        from suspkit.sweep import design_point  # the linkage solver, only when needed

        corner = corner_from_dict(data, source=str(file))
        design = design_point(corner)
        report_warnings(corner_warnings(corner, design), strict)
        console.print(corner_table(corner, data.get("units", "mm")))
        console.print(points_table(corner))
        console.print(design_table(design))
    console.print(f"[green]ok[/green]: {file}", highlight=False)


# AxleRollValues fields shown, in order (labels, units and digits: suspkit.fields)
AXLE_ROWS = ("roll_center_height_mm", "roll_steer_deg_per_deg", "roll_camber_deg_per_deg",
             "spring_motion_ratio", "track_mm")


def axle_tables(axle, values) -> tuple[Table, Table]:
    """An axle file's type, links and wheels; its solved design values
    (:class:`suspkit.linkage.dependent.AxleRollValues`)."""
    about = Table(title=escape(axle.name), show_header=False)
    about.add_column("key", style="bold")
    about.add_column("value")
    for key, value in (
            ("file", axle.source), ("type", f"{axle.type}: {AXLE_TYPES[axle.type].about}"),
            ("links", ", ".join(link.name for link in axle.links) or "-"),
            ("wheel center (left) [mm]", _xyz(axle.wheel_center_left_mm)),
            ("wheel radius / width [mm]",
             f"{axle.wheel_radius_mm:.2f} / {axle.wheel_width_mm:.1f}")):
        about.add_row(escape(key), escape(value))
    solved = Table(title="design point (solved axle)")
    for column in ("quantity", "value", "unit"):
        solved.add_column(column, justify="right" if column == "value" else "left")
    for key in AXLE_ROWS:
        value, spec = getattr(values, key), field(key)
        solved.add_row(escape(spec.caption), f"{value:.{spec.digits}f}", spec.unit or "-")
    return about, solved


def truck_table(truck) -> Table:
    """Masses, circuit, static pressures and mode rates of a hydro-pneumatic truck
    (:class:`suspkit.struts.truck.TruckParams`)."""
    from suspkit.struts.modes import circuit_mode_rates

    circuit = truck.build_circuit()
    modes = circuit_mode_rates(circuit, truck.layout(), *truck.bars_Nm_per_rad())
    table = Table(title=escape(f"{truck.name} ({TRUCK_MODEL})"), show_header=False)
    table.add_column("key", style="bold")
    table.add_column("value")
    rows = [("sprung / axle masses [kg]", f"{truck.sprung_mass_kg:g} / "
             f"{truck.front_axle_mass_kg:g} / {truck.rear_axle_mass_kg:g}"),
            ("wheelbase [m]", f"{truck.wheelbase_m:.3f}"),
            ("circuit", f"{circuit.name} ({circuit.topology}, {circuit.valves} valves)"),
            ("static pressures [MPa]", ", ".join(f"{p / 1e6:.3f}" for p in circuit.pressure_Pa)),
            ("bounce / warp [N/m]", f"{modes.bounce_N_per_m:.4g} / {modes.warp_N_per_m:.4g}"),
            ("roll / pitch [N m/rad]",
             f"{modes.roll_Nm_per_rad:.4g} / {modes.pitch_Nm_per_rad:.4g}")]
    for key, value in rows:
        table.add_row(escape(key), escape(value))
    return table


def _xyz(p) -> str:
    return "[" + ", ".join(f"{v:.2f}" for v in p) + "]"


def corner_table(corner: Corner, units: str) -> Table:
    """Type, side, wheel and counts of a corner."""
    table = Table(title=f"{corner.name}", show_header=False)
    table.add_column("key", style="bold")
    table.add_column("value")
    rows = [
        ("file", corner.source), ("type", corner.type), ("side", f"{corner.side} (file)"),
        ("steered", "yes (rack)" if corner.steered else "no (fixed toe link)"),
        ("file units", f"{units} (shown in mm)"),
        ("wheel center [mm]", _xyz(corner.wheel_center_mm)),
        ("wheel radius / width [mm]",
         f"{corner.wheel_radius_mm:.2f} / {corner.wheel_width_mm:.1f}"),
        ("static camber / toe [deg]", f"{corner.static_camber_deg:+.3f} / "
                                      f"{corner.static_toe_deg:+.3f}"),
        ("points", f"{len(corner.points)}"),
        ("anti-roll-bar link", "yes" if corner.has_arb else "no"),
    ]
    for key, value in rows:
        table.add_row(escape(key), escape(value))
    return table


def points_table(corner: Corner) -> Table:
    """Every hardpoint (ISO, mm) with the body its moving end is on."""
    table = Table(title="hardpoints (ISO 8855, left corner, mm)")
    for column in ("point", "x", "y", "z", "on"):
        table.add_column(column, justify="right" if column in "xyz" else "left")
    for key, p in corner.points.items():
        table.add_row(key, f"{p[0]:.2f}", f"{p[1]:.2f}", f"{p[2]:.2f}", corner.attach.get(key, ""))
    return table


def design_table(design: DesignPoint) -> Table:
    """The solved design-point values."""
    table = Table(title="design point (solved kinematics)")
    for column in ("quantity", "value", "unit"):
        table.add_column(column, justify="right" if column == "value" else "left")
    for key in DESIGN_ROWS:
        value, spec = getattr(design, key), field(key)
        text = "-" if value is None or not np.isfinite(value) else f"{value:.{spec.digits}f}"
        table.add_row(escape(spec.caption), text, spec.unit or "-")
    return table


def vehicle_tables(vehicle, kinematics: dict) -> tuple[Table, Table]:
    """The vehicle's wheelbase, mass and CG; then per axle its corner, rates,
    tire and ``kinematics`` (file overrides or the solved corner:
    :func:`suspkit.design.kinematics.vehicle_kinematics`)."""
    mass = vehicle.mass
    whole = Table(title=f"{vehicle.name} (vehicle)", show_header=False)
    whole.add_column("key", style="bold")
    whole.add_column("value")
    for key, value in (
            ("file", vehicle.source), ("wheelbase [mm]", f"{vehicle.wheelbase_m * 1e3:.1f}"),
            ("total / sprung mass [kg]", f"{mass.total_kg:.1f} / {mass.sprung_kg:.1f}"),
            ("CG height [mm]", f"{mass.cg_height_m * 1e3:.1f}"),
            ("CG behind front axle [mm]", f"{mass.cg_to_front_axle_m * 1e3:.1f}"),
            ("steering ratio", _opt(vehicle.steering_ratio, 2))):
        whole.add_row(escape(key), escape(value))
    table = Table(title="axles")
    for column in ("quantity", "front", "rear", "unit"):
        table.add_column(column, justify="left" if column in ("quantity", "unit") else "right")
    axles = (vehicle.front, vehicle.rear)

    def row(label: str, values, unit: str) -> None:
        table.add_row(label, *values, unit)

    row("corner file", [Path(a.corner.source).name if a.corner else "-" for a in axles], "")
    if any(a.axle_file is not None for a in axles):
        row("axle file", [Path(a.axle_file.source).name if a.axle_file else "-" for a in axles],
            "")
    row("type", [a.corner.type if a.corner else a.axle_file.type if a.axle_file else "-"
                 for a in axles], "")
    row("unsprung mass per wheel", [f"{mass.unsprung_front_kg:.1f}",
                                    f"{mass.unsprung_rear_kg:.1f}"], "kg")
    row("spring rate (at spring)", [_opt(a.spring_rate_N_per_m, 0) for a in axles], "N/m")
    row("wheel rate (given)", [_opt(a.wheel_rate_N_per_m, 0) for a in axles], "N/m")
    row("tire radius", [f"{a.tire.radius_m * 1e3:.1f}" for a in axles], "mm")
    from suspkit.design.chain import anti_geometry
    from suspkit.vehicle import KINEMATIC_KEYS

    for key in ("track_mm", "roll_center_height_mm", "motion_ratio", "roll_camber_deg_per_deg"):
        name, _, to_si = KINEMATIC_KEYS[key]          # shown in the file's units
        spec = field(key)
        row(spec.label, [f"{getattr(kinematics[a.name], name) / to_si:.{spec.digits}f}"
                         for a in axles], spec.unit or "-")
    row("ARB", ["yes" if a.arb else "no" for a in axles], "")
    row("brake / drive share", [f"{a.brake_share:.2f} / {a.drive_share:.2f}" for a in axles], "")
    anti = anti_geometry(vehicle, kinematics)
    if anti is not None:
        row("anti-dive / anti-lift (braking)", [f"{anti.anti_dive_front_pct.value:.1f}",
                                                f"{anti.anti_lift_rear_pct.value:.1f}"], "%")
        row("anti-lift / anti-squat (drive)", [f"{anti.anti_lift_front_pct.value:.1f}",
                                               f"{anti.anti_squat_rear_pct.value:.1f}"], "%")
    return whole, table


def _opt(value: float | None, digits: int) -> str:
    return "-" if value is None else f"{value:.{digits}f}"
