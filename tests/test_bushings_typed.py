"""Typed compliances and adjusters on the corner (``corner.compliances``,
``corner.adjusters``) instead of a string-keyed side channel; the bushing
types below suspkit.hardpoints (reading a corner imports no loads code);
``[bushings]`` at every two-force link end, acting in series with the link."""

import subprocess
import sys
import tomllib

import numpy as np
import pytest
from test_loads_generic import five_link  # noqa: F401 (the fixture)

from suspkit.adjusters import Adjuster
from suspkit.compliances import Bushing, Compliances, bushing_places, link_ends
from suspkit.errors import SuspkitInputError
from suspkit.hardpoints import corner_from_dict
from suspkit.linkage import Linkage
from suspkit.loads.compliance import contact_compliance


def corner_with(bushings: dict, adjusters: dict | None = None, name="ecoprt_front"):
    data = tomllib.loads(open(f"hardpoints/{name}.toml").read())
    data["bushings"] = {"lca_front": {"radial_N_per_mm": 5000.0, "axial_N_per_mm": 1200.0},
                        "lca_rear": {"radial_N_per_mm": 3000.0, "axial_N_per_mm": 800.0},
                        **bushings}
    if adjusters:
        data["adjusters"] = adjusters
    return corner_from_dict(data, source=name)


def test_the_corner_holds_typed_compliances_and_adjusters():
    corner = corner_with({"tie_rod_N_per_mm": 20000.0},
                         {"toe": {"kind": "length", "at": "tie_rod", "pitch_mm": 1.5,
                                  "end": "inner"}})
    assert isinstance(corner.compliances, Compliances)
    assert corner.compliances.bushings["lca_front"] == Bushing(5000.0, 1200.0)
    assert corner.adjusters == (Adjuster("toe", "length", "tie_rod", pitch_mm=1.5,
                                         end="inner"),)
    # the file form round-trips
    again = corner_with({}, {a.name: a.to_table() for a in corner.adjusters})
    assert again.adjusters == corner.adjusters
    assert corner.mirrored().compliances is corner.compliances


def test_reading_a_corner_imports_no_loads_code():
    code = ("import sys, suspkit.hardpoints as h; h.load_corner('hardpoints/"
            "ecoprt_front_bushed.toml'); print(sorted(m for m in sys.modules "
            "if m.startswith('suspkit.loads')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"


def kc_matrix(corner):
    state = Linkage(corner).solve_path(np.array([10.0]))[0]
    return contact_compliance(corner, state, corner.compliances)


def test_a_link_end_bushing_is_a_spring_in_series_with_the_link():
    """A tie rod of 30 kN/mm with a 60 kN/mm bushing at its outer end is a
    20 kN/mm tie rod; a bushing of 20 kN/mm at its rack end alone, too."""
    reference = kc_matrix(corner_with({"tie_rod_N_per_mm": 20000.0}))
    series = kc_matrix(corner_with({"tie_rod_N_per_mm": 30000.0, "tie_rod_outer": {
        "radial_N_per_mm": 1.0, "axial_N_per_mm": 60000.0}}))
    alone = kc_matrix(corner_with({"tie_rod_inner": {"radial_N_per_mm": 1.0,
                                                     "axial_N_per_mm": 20000.0}}))
    scale = np.abs(reference).max()
    assert np.abs(series - reference).max() < 1e-9 * scale
    assert np.abs(alone - reference).max() < 1e-9 * scale
    rigid = kc_matrix(corner_with({}))
    assert np.abs(rigid - reference).max() > 1e-3 * scale   # the tie rod's rate shows


def test_bushings_go_on_every_link_end_by_the_templates_naming():
    links = ("upper_front_link", "upper_rear_link", "lower_front_link", "lower_rear_link",
             "tie_rod")
    points = {f"{k}_{e}": None for k in links for e in ("inner", "outer")}
    points.update(spring_inner=None, spring_outer=None, arb_link_inner=None,
                  arb_link_outer=None, arb_pivot=None)
    assert sorted(link_ends(points)) == sorted(f"{k}_{e}" for k in links
                                               for e in ("inner", "outer"))
    places = bushing_places(points, ("spring_inner", "arb_pivot", "upper_front_link_inner"))
    assert places.count("upper_front_link_inner") == 1 and "spring_inner" not in places
    # a push-rod corner's rod ends and a toe link's ends are valid keys
    corner = corner_with({"rod_outer": {"radial_N_per_mm": 1.0, "axial_N_per_mm": 5e4}},
                         name="pushrod_fsae")
    assert "rod_outer" in corner.compliances.bushings


def test_a_bushing_off_the_mechanism_is_named(five_link):  # noqa: F811
    comp = Compliances({"spring_inner": Bushing(1000.0, 1000.0)})
    state = Linkage(five_link).solve_path(np.array([0.0]))[0]
    with pytest.raises(SuspkitInputError, match="bushings.spring_inner: is no chassis pivot"):
        contact_compliance(five_link, state, comp)
