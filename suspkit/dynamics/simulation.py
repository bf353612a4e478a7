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
        variant = vary_params(self.params, field, values)
        batch = simulate_batch(variant, self.maneuver, self.options, kin=self.kinematics,
                               **solver)
        return [self._tagged(batch.run(k, self.params, self.maneuver, self.options))
                for k in range(values.size)]

    def _tagged(self, result: SimulationResult) -> SimulationResult:
        result.meta["notes"] = self.params.meta["notes"]
        result.meta["tire_source"] = self.params.meta["tire_source"]
        return result


def vary_params(params: VehicleParams, field: str, values) -> VehicleParams:
    """``params`` with the field ``field`` (``NAME`` of the body, ``front.NAME`` /
    ``rear.NAME`` of an axle) set to the (N,) ``values``: the one check of a batch's
    field (``Simulation.run_batch``, ``suspkit simulate --vary``). Only a field that
    holds a number varies (not the name, the notes, the tire tables or the struts);
    otherwise :class:`SuspkitInputError` with key ``vary``."""
    axle, _, name = field.strip().rpartition(".")
    if axle not in ("", "front", "rear"):
        raise SuspkitInputError(f"{field!r}: use FIELD or front.FIELD / rear.FIELD",
                                key="vary")
    target = getattr(params, axle) if axle else params
    value = getattr(target, name, None) if name in _field_names(target) else None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise SuspkitInputError(f"no numeric field {name!r}", key="vary")
    values = np.asarray(values, dtype=float)
    return (params.with_values(**{axle: {name: values}}) if axle
            else params.with_values(**{name: values}))


def _field_names(obj) -> set[str]:
    from dataclasses import fields

    return {f.name for f in fields(obj)}
