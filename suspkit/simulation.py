"""``Simulation(vehicle, maneuver, model=..., options).run()``: one simulation over every
vehicle model (:mod:`suspkit.models`), the public road to a run.

The model is the one named (``model="heavy-6dof-m1"`` or a model object), else the
vehicle file's ``model``, else the 14-DOF default. The model builds its parameters
once (a vehicle file's model through the vehicle's design: only the design reaches the
model, so a value the file sets reaches every part of it), resolves the manoeuvre (a
:class:`~suspkit.dynamics.maneuvers.ManeuverSpec` in physical inputs,
:mod:`suspkit.maneuvers`) against them and runs it; bad inputs raise
:class:`~suspkit.errors.SuspkitInputError` here, before anything runs.
"""

from __future__ import annotations

import numpy as np

from suspkit import models


class Simulation:
    """One vehicle and one manoeuvre. ``vehicle``: what the model reads (a
    :class:`~suspkit.vehicle.Vehicle`, designed here as built, or its
    :class:`~suspkit.design.results.VehicleDesign`; the seed-004 truck's
    :class:`~suspkit.struts.truck.TruckParams`); ``maneuver``: a manoeuvre
    spec (``sk.maneuvers.step_steer(...)``); ``model`` a registered name or model
    object; ``options`` the model's typed options (for the 14-DOF model a
    :class:`~suspkit.dynamics.model.ModelOptions`), or their fields as keywords
    (``variant="1"``, ``kinematics_table=True`` ...)."""

    def __init__(self, vehicle, maneuver, options=None, *, model=None, **option_fields):
        if options is not None and option_fields:
            raise TypeError("give options or its fields as keywords, not both")
        self.model = models.resolve(vehicle, model)
        self.options = options if options is not None \
            else self.model.model_options(option_fields)
        self.setup = self.model.setup(vehicle, self.options)
        self.params = self.setup.params
        self.design = self.setup.design
        self.kinematics = self.setup.tables
        self.spec = maneuver
        self.maneuver = self.model.maneuver(maneuver, self.setup, self.options)

    def run(self, **solver):
        """One run (``solver`` keywords go to the model's single-run integrator, e.g.
        ``method``, ``rtol``); a :class:`~suspkit.dynamics.results.SimulationResult`."""
        return self.model.run(self.setup, self.maneuver, self.options, **solver)

    def run_batch(self, field: str, values, **solver) -> list:
        """One run per value of the parameter field ``field`` (for the 14-DOF model a
        :class:`~suspkit.dynamics.params.VehicleParams` field, ``front.`` / ``rear.``
        for an axle's, e.g. ``front.arb_roll_stiffness_Nm_per_rad``), all with the
        model's compiled fixed-step integrator."""
        variants = self.model.vary(self.setup, field, np.asarray(values, dtype=float))
        return self.model.run_batch(variants, self.maneuver, self.options, self.setup,
                                    **solver)
