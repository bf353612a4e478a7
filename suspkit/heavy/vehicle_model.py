"""The Abbassi et al. 6-DOF heavy-vehicle model (seed 003) as three
:class:`suspkit.models.VehicleModel` objects: M1, M2 (spec reading R2, one rigid body on
the springs) and M2 as eq 9 prints it (R1). Parameters from the vehicle file's design
(:func:`~suspkit.heavy.params.heavy_params_from_vehicle`), the library's manoeuvres but
the rough road, ``solve_ivp`` RK45 single runs. Importing this module loads no compiled code."""

from __future__ import annotations

from collections.abc import Mapping

from suspkit.dynamics.harness import ModelSetup
from suspkit.dynamics.vehicle_model import LibraryModel, NoBatch, check_options, offered

#: the library's manoeuvres this model does not run, and why
EXCLUDED = {"rough_road": "needs a road input the 6-DOF heavy-vehicle model does not have"}


class Heavy6Dof(NoBatch, LibraryModel):
    """One form of the seed-003 model; ``form`` "M1" / "M2", ``m2_reading`` "rigid" /
    "literal" are fixed by the model, the other
    :class:`~suspkit.heavy.simulate.HeavyOptions` fields are its options."""

    options = {"partners": True, "coriolis_exact": False, "pitch_gravity": "printed",
               "slip_reference": "G"}
    excluded = EXCLUDED
    takes_design = False

    def __init__(self, name: str, description: str, form: str, m2_reading: str = "rigid"):
        self.name, self.description = name, description
        self.form, self.m2_reading = form, m2_reading

    def model_options(self, given: Mapping | None = None):
        """The :class:`~suspkit.heavy.simulate.HeavyOptions` of ``given``, this model's
        form fixed."""
        from suspkit.heavy.simulate import HeavyOptions

        given = dict(given or {})
        check_options(self, given, list(self.options))
        return HeavyOptions(**{**self.options, **given, "form": self.form,
                               "m2_reading": self.m2_reading})

    def setup(self, source, options) -> ModelSetup:
        """``source``: a :class:`~suspkit.vehicle.Vehicle` (or a design of one: its
        vehicle)."""
        from suspkit.design.results import VehicleDesign
        from suspkit.heavy.params import heavy_params_from_vehicle

        vehicle = source.inputs if isinstance(source, VehicleDesign) else source
        params = heavy_params_from_vehicle(vehicle)
        return ModelSetup(params, None, None, params.meta["notes"], params.meta["tire_source"],
                          params.meta.get("warnings", []))

    def maneuver(self, spec, setup: ModelSetup, options):
        from suspkit.heavy.model import proxy_row

        return offered(self, spec).build_for(setup.params.steering_ratio,
                              proxy_row(options.packed(setup.params)))

    def run(self, setup: ModelSetup, maneuver, options, **solver):
        from suspkit.heavy.simulate import simulate_heavy

        result = simulate_heavy(setup.params, maneuver, options, **solver)
        form = options.form if options.form == "M1" else f"M2 {options.m2_reading}"
        result.meta["description"] = f"{maneuver.description}, {form}"
        return setup.tag(result)

    def state_size(self, setup: ModelSetup) -> int:
        from suspkit.heavy.model import NX

        return NX

    def signal_names(self, setup: ModelSetup) -> tuple[str, ...]:
        from suspkit.heavy.model import SIGNAL_NAMES

        return SIGNAL_NAMES


MODELS = (
    Heavy6Dof("heavy-6dof-m1", "Abbassi et al. 6-DOF heavy vehicle (seed 003), M1: sprung, "
              "unsprung and whole-vehicle CGs", "M1"),
    Heavy6Dof("heavy-6dof-m2", "Abbassi et al. 6-DOF heavy vehicle (seed 003), M2: one CG, "
              "the whole vehicle one rigid body on the springs (spec reading R2)", "M2"),
    Heavy6Dof("heavy-6dof-m2-literal", "Abbassi et al. 6-DOF heavy vehicle (seed 003), M2 as "
              "eq 9 prints it (spec reading R1: M_s with h_p -> h)", "M2", "literal"),
)
