"""The Ghike & Shim 14-DOF roll model (seed 000) as a :class:`suspkit.models.VehicleModel`:
parameters from the vehicle's design (:func:`~suspkit.dynamics.vehicle_params.params_from_design`),
the library's manoeuvres but the crosswind, ``solve_ivp`` single runs and the compiled
ETDRK4 batch. Importing this module loads no compiled code (the model's code loads on the first
run)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import fields, replace

import numpy as np

from suspkit.dynamics.harness import ModelSetup
from suspkit.errors import SuspkitInputError

#: the library's manoeuvres this model does not run, and why
EXCLUDED = {"crosswind": "needs a wind input the 14-DOF model does not have"}


def check_options(model, given: Mapping, known) -> None:
    """``given`` option names all in ``known``, else the one error naming ``model``'s."""
    unknown = [k for k in given if k not in known]
    if unknown:
        raise SuspkitInputError(f"option {', '.join(unknown)} does not apply to model "
                                f"{model.name!r} (its options: {', '.join(known) or 'none'})",
                                key=unknown[0])


def library_spec(model, name: str, inputs: Mapping):
    """The library's :class:`~suspkit.dynamics.maneuvers.ManeuverSpec` ``name`` with the
    manoeuvre options ``inputs``, checked against the manoeuvres ``model`` runs
    (``model.excluded``: library names it does not, with why)."""
    from suspkit.dynamics.maneuvers import ManeuverSpec

    return offered(model, ManeuverSpec.of(name, **inputs))


def offered(model, spec):
    """``spec`` (a library manoeuvre) if ``model`` runs it, else the one error saying
    why not (``model.excluded``)."""
    if spec.name in model.excluded:
        raise SuspkitInputError(f"{spec.name.replace('_', '-')!r} "
                                f"{model.excluded[spec.name]}", key="maneuver")
    return spec


def library_maneuvers(excluded: Mapping) -> tuple[str, ...]:
    """The library's manoeuvre names but ``excluded``."""
    from suspkit.dynamics.maneuvers import BUILDERS

    return tuple(k for k in BUILDERS if k not in excluded)


class NoBatch:
    """A model without a fixed-step batch: ``vary`` (and so ``run_batch``) refuses."""

    batch = None

    def vary(self, setup: ModelSetup, field: str, values) -> ModelSetup:
        raise SuspkitInputError(f"the {self.name} model runs no batch; --vary runs the "
                                f"{GhikeShim14Dof.name} model", key="vary")

    def run_batch(self, setup: ModelSetup, maneuver, options, base, **solver):
        return self.vary(setup, "", ())


class LibraryModel:
    """A model of a vehicle file running the manoeuvre library: ``excluded`` the library
    manoeuvres it does not run, with why."""

    excluded: Mapping[str, str] = {}

    @property
    def maneuvers(self) -> tuple[str, ...]:
        return library_maneuvers(self.excluded)

    def read(self, path):
        from suspkit.vehicle import load_vehicle

        return load_vehicle(path)

    def spec(self, name: str, inputs: Mapping):
        return library_spec(self, name, inputs)


class GhikeShim14Dof(LibraryModel):
    """The seed-000 14-DOF model (its paper's variants and suspkit's switches are the
    fields of :class:`~suspkit.dynamics.model.ModelOptions`)."""

    name = "ghike-shim-14dof"
    description = "Ghike & Shim 14-DOF roll model (seed 000), from the design chain"
    #: the options a vehicle file or the command line may set (any ModelOptions field
    #: may be given through the API)
    options = {"variant": "1", "gyroscopic": False, "relaxation": False,
               "kinematics_table": False, "tire_camber": False}
    excluded = EXCLUDED
    batch = "ETDRK4 fixed step"
    takes_design = True             # setup takes a VehicleDesign (the CLI's, solved once)

    def model_options(self, given: Mapping | None = None):
        """The :class:`~suspkit.dynamics.model.ModelOptions` of ``given`` (any of its
        fields; others raise)."""
        from suspkit.dynamics.model import ModelOptions

        given = dict(given or {})
        check_options(self, given, [f.name for f in fields(ModelOptions)])
        return ModelOptions(**given)

    def setup(self, source, options) -> ModelSetup:
        """``source``: a :class:`~suspkit.vehicle.Vehicle` (designed here, as built) or its
        :class:`~suspkit.design.results.VehicleDesign`."""
        from suspkit.design.results import VehicleDesign
        from suspkit.dynamics.vehicle_params import (
            kinematics_tables,
            params_from_design,
            require_inertias,
        )
        from suspkit.vehicle_design import design

        if isinstance(source, VehicleDesign):
            result = source
        else:
            require_inertias(source)           # before the design: the first thing missing
            result = design(source, size=False)
        params = params_from_design(result)
        tables = kinematics_tables(result) if options.kinematics_table else None
        return ModelSetup(params, tables, result, params.meta["notes"],
                          params.meta["tire_source"])

    def maneuver(self, spec, setup: ModelSetup, options):
        return offered(self, spec).build(setup.params)

    def run(self, setup: ModelSetup, maneuver, options, **solver):
        from suspkit.dynamics.integrate import simulate

        return setup.tag(simulate(setup.params, maneuver, options, kin=setup.tables,
                                  **solver))

    def vary(self, setup: ModelSetup, field: str, values) -> ModelSetup:
        """``setup`` with the parameter ``field`` set to the (N,) ``values``
        (:func:`vary_params`, the one check of a batch's field)."""
        from suspkit.dynamics.params import pack

        params = vary_params(setup.params, field, values)
        try:
            pack(params)                       # every variant a valid vehicle
        except SuspkitInputError as err:
            raise SuspkitInputError(f"{field.strip()}: {err.message}", key="vary") from None
        return replace(setup, params=params)

    def run_batch(self, setup: ModelSetup, maneuver, options, base, **solver):
        """Every variant of ``setup`` (fields of shape (N,)) with the compiled
        fixed-step integrator; ``base`` the setup they were varied from."""
        from suspkit.dynamics.integrate import simulate_batch

        batch = simulate_batch(setup.params, maneuver, options, kin=setup.tables, **solver)
        return [base.tag(batch.run(k, base.params, maneuver, options))
                for k in range(batch.signals.shape[0])]

    def state_size(self, setup: ModelSetup) -> int:
        from suspkit.dynamics.model import NX

        return NX

    def signal_names(self, setup: ModelSetup) -> tuple[str, ...]:
        from suspkit.dynamics.model import SIGNAL_NAMES

        return SIGNAL_NAMES


def vary_params(params, field: str, values):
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
    return {f.name for f in fields(obj)}
