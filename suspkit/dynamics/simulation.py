"""``Simulation(vehicle, maneuver, options).run()``: the 14-DOF model on a
vehicle, the public road to a simulation.

The vehicle goes through its design (:func:`suspkit.design.chain.design`,
as built: targets do not apply) and only the design reaches the model
(:func:`~suspkit.dynamics.vehicle_params.params_from_design`,
:func:`~suspkit.dynamics.vehicle_params.kinematics_tables`), so a value the
file sets reaches every part of the model. The manoeuvre is a
:class:`~suspkit.dynamics.maneuvers.ManeuverSpec` in physical inputs
(:mod:`suspkit.maneuvers`), resolved against this vehicle here.
"""

from __future__ import annotations

import numpy as np

from suspkit.design.results import VehicleDesign
from suspkit.dynamics.integrate import simulate, simulate_batch
from suspkit.dynamics.maneuvers import ManeuverSpec
from suspkit.dynamics.model import ModelOptions
from suspkit.dynamics.params import VehicleParams
from suspkit.dynamics.results import SimulationResult
from suspkit.dynamics.vehicle_params import kinematics_tables, params_from_design
from suspkit.errors import SuspkitInputError
from suspkit.vehicle import Vehicle


class Simulation:
    """One vehicle and one manoeuvre. ``vehicle``: a :class:`~suspkit.vehicle.Vehicle`
    (designed here) or its :class:`~suspkit.design.results.VehicleDesign`;
    ``maneuver``: a :class:`ManeuverSpec`; ``options`` a
    :class:`~suspkit.dynamics.model.ModelOptions`, or its fields as keywords
    (``variant="1"``, ``kinematics_table=True`` ...). Bad inputs raise
    :class:`~suspkit.errors.SuspkitInputError` here, before anything runs."""

    def __init__(self, vehicle: Vehicle | VehicleDesign, maneuver: ManeuverSpec,
                 options: ModelOptions | None = None, **option_fields):
        from suspkit.design.chain import design

        if options is not None and option_fields:
            raise TypeError("give options or its fields as keywords, not both")
        self.design = vehicle if isinstance(vehicle, VehicleDesign) \
            else design(vehicle, size=False)
        self.params: VehicleParams = params_from_design(self.design)
        self.options = options or ModelOptions(**option_fields)
        self.kinematics = kinematics_tables(self.design) if self.options.kinematics_table \
            else None
        self.spec = maneuver
        self.maneuver = maneuver.build(self.params)

    def run(self, **solver) -> SimulationResult:
        """One run (``solve_ivp`` LSODA with events; ``solver`` keywords go to
        :func:`suspkit.dynamics.integrate.simulate`)."""
        result = simulate(self.params, self.maneuver, self.options, kin=self.kinematics,
                          **solver)
        return self._tagged(result)

    def run_batch(self, field: str, values, **solver) -> list[SimulationResult]:
        """One run per value of the :class:`~suspkit.dynamics.params.VehicleParams`
        field ``field`` (``front.`` / ``rear.`` for an axle's, e.g.
        ``front.arb_roll_stiffness_Nm_per_rad``), all with the compiled fixed-step
        integrator (:func:`~suspkit.dynamics.integrate.simulate_batch`)."""
        values = np.asarray(values, dtype=float)
        axle, _, name = field.rpartition(".")
        if axle not in ("", "front", "rear"):
            raise SuspkitInputError(f"{field!r}: use FIELD or front.FIELD / rear.FIELD",
                                    key="vary")
        target = getattr(self.params, axle) if axle else self.params
        if not hasattr(target, name) or name in ("name", "meta", "magic_formula"):
            raise SuspkitInputError(f"no numeric field {name!r}", key="vary")
        variant = (self.params.with_values(**{axle: {name: values}}) if axle
                   else self.params.with_values(**{name: values}))
        batch = simulate_batch(variant, self.maneuver, self.options, kin=self.kinematics,
                               **solver)
        return [self._tagged(batch.run(k, self.params, self.maneuver, self.options))
                for k in range(values.size)]

    def _tagged(self, result: SimulationResult) -> SimulationResult:
        result.meta["notes"] = self.params.meta["notes"]
        result.meta["tire_source"] = self.params.meta["tire_source"]
        return result
