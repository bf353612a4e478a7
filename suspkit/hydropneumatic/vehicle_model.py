"""The Cao, Rakheja & Su 14-DOF truck on hydro-pneumatic struts and circuits (seed 004) as
a :class:`suspkit.models.VehicleModel`: its parameters from its file, read by the one
vehicle reader (:func:`suspkit.vehicle.load_vehicle`: the truck's own layout through
:func:`~suspkit.struts.truck.truck_from_dict`, kept as the vehicle's ``model_params``),
seed 004's four manoeuvres
(:mod:`suspkit.hydropneumatic.maneuvers`: the library's braking-in-turn and split-mu
with seed 004's values, the truck's steady-turn and ride; rough-road is the ride),
``solve_ivp`` LSODA single runs and the compiled RK4 for the ride. Importing this
module loads no compiled code."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace
from os import PathLike

from suspkit.dynamics.harness import ModelSetup
from suspkit.dynamics.vehicle_model import NoBatch, check_options
from suspkit.errors import SuspkitInputError
from suspkit.hydropneumatic import MODEL_NAME

NOTES = ("Seed 004 (Cao, Rakheja & Su) 14-DOF solid-axle truck; manoeuvre amplitudes and "
         "the vehicle are the spec's choices (docs/dynamics.md), not the paper's data")
TIRE_SOURCE = ("spec fixture tires: MF shape of suspkit's default set with C_s = 10 Fz, "
               "C_alpha = 6 Fz / rad, peak mu Fz")
ALIASES = {"rough-road": "ride"}      # the library's name -> this model's manoeuvre


@dataclass(frozen=True)
class HydroModelOptions:
    """``configuration``: the circuit configuration over the file's (None: the file's);
    ``solver``: the :class:`~suspkit.hydropneumatic.simulate.HydroOptions`."""

    configuration: str | None
    solver: object


@dataclass(frozen=True)
class HydroManeuverSpec:
    """One of seed 004's manoeuvres (``name`` a key of
    :data:`suspkit.hydropneumatic.maneuvers.BUILDERS`) with its builder's keyword
    ``options`` and the friction scale of every tire."""

    name: str
    options: tuple[tuple[str, object], ...] = ()
    friction_scale: float = 1.0

    def with_friction(self, scale: float) -> HydroManeuverSpec:
        """The same manoeuvre on a road whose friction is ``scale`` times the tires'."""
        return replace(self, friction_scale=float(scale))


class Hydropneumatic14Dof(NoBatch):
    """The seed-004 truck model."""

    name = MODEL_NAME
    description = ("Cao, Rakheja & Su 14-DOF two-axle truck on hydro-pneumatic struts and "
                   "circuits (seed 004; U1, U1bar, C1-C3, C1r)")
    options = {"configuration": None, "inertia_groups": "as_printed",
               "axle_roll_center_moment": True, "differential_lateral": True,
               "roll_axis_slip": False}
    takes_design = False

    @property
    def maneuvers(self) -> tuple[str, ...]:
        from suspkit.hydropneumatic.maneuvers import BUILDERS

        return tuple(BUILDERS)

    def read(self, path):
        from suspkit.vehicle import load_vehicle

        vehicle = load_vehicle(path)
        self._truck(vehicle)            # a vehicle-layout file: the one-line error here
        return vehicle

    def _truck(self, source):
        """The :class:`~suspkit.struts.truck.TruckParams` of ``source`` (itself, or a
        vehicle read from a truck file); a vehicle-layout vehicle is an error."""
        from suspkit.struts.truck import TruckParams

        if isinstance(source, TruckParams):
            return source
        if getattr(source, "model_params", None) is None:
            raise SuspkitInputError(
                f"the {self.name} model runs a file in the seed-004 truck's layout ([mass], "
                "[geometry], [tires], [circuit]: hardpoints/hydropneumatic_truck.toml), not a "
                "vehicle file's", source=getattr(source, "source", None), key="model")
        return source.model_params

    def model_options(self, given: Mapping | None = None) -> HydroModelOptions:
        from suspkit.hydropneumatic.simulate import HydroOptions
        from suspkit.struts.circuit import CONFIGURATIONS

        given = dict(given or {})
        check_options(self, given, list(self.options))
        config = given.pop("configuration", None)
        if config is not None and config not in CONFIGURATIONS:
            raise SuspkitInputError(f"unknown circuit configuration {config!r} (known: "
                                    f"{', '.join(CONFIGURATIONS)})", key="configuration")
        names = {f.name for f in fields(HydroOptions)}
        return HydroModelOptions(config, HydroOptions(**{k: v for k, v in given.items()
                                                         if k in names}))

    def setup(self, source, options: HydroModelOptions) -> ModelSetup:
        """``source``: a :class:`~suspkit.struts.truck.TruckParams`, a vehicle read
        from a truck file (its ``model_params``), or the file."""
        if isinstance(source, str | PathLike):
            source = self.read(source)
        truck = self._truck(source)
        if options.configuration is not None:
            truck = truck.with_configuration(options.configuration)
            truck.build_circuit()
        return ModelSetup(truck, None, None, NOTES, TIRE_SOURCE)

    def spec(self, name: str, inputs: Mapping) -> HydroManeuverSpec:
        """Seed 004's manoeuvre ``name`` (``-`` or ``_``) with the command's options
        (``speed_kmh`` in km/h, in m/s for the steady turn's builder, ``road_class``
        for the ride's road)."""
        key = name.replace("_", "-").lower()
        key = ALIASES.get(key, key)
        if key not in self.maneuvers:
            raise SuspkitInputError(f"manoeuvre {name!r} is not offered by {self.name} "
                                    f"(known: {', '.join(self.maneuvers)})", key="maneuver")
        given = {k: v for k, v in inputs.items() if v is not None}
        if key == "steady-turn" and "speed_kmh" in given:
            from suspkit.dynamics.maneuvers import check_speed_kmh

            given["speed_m_s"] = check_speed_kmh(given.pop("speed_kmh"))
        if key == "ride" and "road_class" in given:
            given["road"] = given.pop("road_class")
        return HydroManeuverSpec(key, tuple(given.items()))

    def maneuver(self, spec, setup: ModelSetup, options):
        from suspkit.dynamics.maneuvers import with_friction
        from suspkit.hydropneumatic.maneuvers import BUILDERS

        if not isinstance(spec, HydroManeuverSpec):   # a library spec of the same name
            spec = replace(self.spec(spec.name, dict(spec.options)),
                           friction_scale=spec.friction_scale)
        mu = spec.friction_scale
        try:
            man = BUILDERS[spec.name](setup.params, **dict(spec.options))
        except TypeError as err:
            raise SuspkitInputError(f"option not accepted by {spec.name}: {err}",
                                    key="maneuver") from None
        return man if mu == 1.0 else with_friction(man, mu)

    def run(self, setup: ModelSetup, maneuver, options: HydroModelOptions, **solver):
        from suspkit.hydropneumatic.simulate import simulate, simulate_fixed

        if maneuver.name == "rough_road":        # the ride: the compiled fixed step
            result = simulate_fixed(setup.params, maneuver, options.solver, **solver)[0]
        else:
            result = simulate(setup.params, maneuver, options.solver, **solver)
        return setup.tag(result)

    def state_size(self, setup: ModelSetup) -> int:
        from suspkit.hydropneumatic.model import NX_BASE

        return NX_BASE + setup.params.build_circuit().n_circuits

    def signal_names(self, setup: ModelSetup) -> tuple[str, ...]:
        from suspkit.hydropneumatic.model import signal_names

        return signal_names(setup.params.build_circuit().n_circuits)
