"""``simulate --vary`` and ``Simulation.run_batch`` check the varied field in one place
(:func:`suspkit.dynamics.vehicle_model.vary_params`): their lists of excluded fields had
drifted apart (the API took ``magic_formula_source``, neither refused ``struts``)."""

import pytest

import suspkit as sk
from suspkit.dynamics.vehicle_model import vary_params
from suspkit.errors import SuspkitInputError
from tests.cli_run import run_cli

GHIKE = "hardpoints/ghike_shim.toml"
HYDRO = "hardpoints/ghike_shim_hydro.toml"


@pytest.fixture(scope="module")
def params():
    return sk.Simulation(sk.load_vehicle(HYDRO),
                         sk.maneuvers.by_name("straight", duration_s=0.1)).params


@pytest.mark.parametrize("field", ["front.magic_formula_source", "front.magic_formula",
                                   "struts", "name", "meta", "front.nonsense", "nonsense"])
def test_a_field_that_holds_no_number_is_refused(params, field):
    with pytest.raises(SuspkitInputError, match=r"vary: no numeric field"):
        vary_params(params, field, [1.0, 2.0])


def test_a_numeric_field_varies(params):
    out = vary_params(params, "front.arb_roll_stiffness_Nm_per_rad", [0.0, 1e4])
    assert list(out.front.arb_roll_stiffness_Nm_per_rad) == [0.0, 1e4]
    with pytest.raises(SuspkitInputError, match=r"use FIELD or front.FIELD"):
        vary_params(params, "side.track_m", [1.0])


@pytest.mark.parametrize("spec", ["front.magic_formula_source=1:2:2", "struts=1:2:2"])
def test_cli_refuses_the_same_fields_naming_file_and_option(capsys, tmp_path, spec):
    res = run_cli(capsys, "simulate", HYDRO, "-m", "straight", "--duration-s", "0.1",
                  "--vary", spec, "--out", tmp_path / "o")
    assert res.code == 2, res.output
    assert res.stderr.strip() == res.stderr.strip().splitlines()[0]
    assert res.stderr.startswith(f"error: {HYDRO}: --vary: no numeric field")
