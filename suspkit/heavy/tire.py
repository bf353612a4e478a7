"""Heavy-truck Magic Formula set for the heavy-vehicle models (seed 003 gives none).

The passenger-car sets saturate at truck loads (the 1987 Bakker-Nyborg-Pacejka
polynomials peak at 22.9 kN and fall to zero at 45.7 kN; the CommonRoad car set
has a load-proportional peak but a car's slip stiffness). This set is a measured
truck tire:

    Goodyear G275 MSA 335/65R22.5 at 95 psi (6.5 bar), MF-Tyre 5.0 property file
    ``335_65R22_5_G275MSA_95psi.tir`` (Calspan flat-track tests, Goodyear export
    10-JUN-2010), FNOMIN 29 912 N, valid 8.9-42.2 kN and +-0.19 rad slip angle,
    shipped with Project Chrono for the FED-Alpha truck
    (``data/vehicle/feda/tires/``, projectchrono/chrono).

Mapped to suspkit's MF 5.2 subset (:mod:`suspkit.dynamics.tire`): the file's
``W-axis`` lateral coefficients carry the sign in PDY1 (-1.1188) with a positive
PDY2; in suspkit's ISO form the peak factor is positive and PKY1 < 0 gives the
sign, so PDY1 = +1.1188 and PDY2 = -0.072812 (the peak friction falls with load,
as the file's does). Kept as in the file: FZ0 = FNOMIN, PCY1, PEY1, PKY1, PKY2
(MF 5.2 ``Ky = PKY1 FZ0 sin(2 atan(Fz / (PKY2 FZ0)))``), PDY3, PHY3, PVY3,
PCX1, PDX1, PDX2, PKX1, RBX1, RBX2, RCX1. Dropped: the load variations of the
curvatures (PEY2, PEX2, PEX3) and of the slip stiffness (PKX2 ~ 0, PKX3), and
the free-rolling shifts PHY1/PHY2/PVY1/PVY2 (ply steer, conicity: a free-rolling
upright wheel carries no force, as with the car set); PEX1 is the file's value
at the nominal load. The file has no combined-slip Fy terms (RBY*, RCY1 = 0) and
combines by the friction ellipse (``FE_METHOD = 'YES'``), which is what the
heavy-vehicle model does with its prescribed Fx.

Resulting properties (``tests/test_heavy_tire.py``): cornering stiffness 6.7 Fz
per rad at the nominal load (199 kN/rad), rising with load up to 42 kN; the
lateral force at 0.19 rad keeps rising with load over the file's whole range.
"""

from __future__ import annotations

TRUCK_MAGIC_FORMULA: dict[str, float] = {
    "FZ0": 29912.0,
    "PCX1": 1.4, "PDX1": 0.84003, "PDX2": -0.065962, "PEX1": -4.5309, "PKX1": 6.3425,
    "PCY1": 0.54764, "PDY1": 1.1188, "PDY2": -0.072812, "PDY3": -1.7244, "PEY1": 0.056372,
    "PKY1": -9.5432, "PKY2": 2.4559, "PHY3": -0.035468, "PVY3": -0.13882,
    "RBX1": 10.0, "RBX2": 6.0, "RCX1": 1.0, "REX1": 0.0,
    "RBY1": 0.0, "RBY2": 0.0, "RBY3": 0.0, "RCY1": 0.0, "REY1": 0.0,
}
#: The wheel loads (N) the tire set's data covers (the .tir file's FZMIN..FZMAX).
TRUCK_LOAD_RANGE_N = (8900.0, 42200.0)
TRUCK_SOURCE = ("Goodyear G275 MSA 335/65R22.5 95 psi, MF-Tyre 5.0 file "
                "335_65R22_5_G275MSA_95psi.tir (Calspan tests, 2010) as shipped by Project "
                "Chrono (data/vehicle/feda/tires), mapped to the MF 5.2 subset "
                "(suspkit.heavy.tire)")
