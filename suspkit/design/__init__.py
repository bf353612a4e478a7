"""Design calculations in SI, small pure functions by topic:

- :mod:`~suspkit.design.rates`: spring / wheel / ride rates, ride frequency,
  roll stiffness, roll gradient;
- :mod:`~suspkit.design.arb`: anti-roll-bar roll stiffness, twist rate, diameter;
- :mod:`~suspkit.design.load_transfer`: banked turns, lateral load transfer, wheel loads;
- :mod:`~suspkit.design.rollover`: SSF, suspended-vehicle threshold, minimum roll stiffness;
- :mod:`~suspkit.design.understeer`: understeer gradient terms, characteristic speed, gains;
- :mod:`~suspkit.design.ride`: quarter-car modes and transmissibility;
- :mod:`~suspkit.design.sizing`: springs and bars from ride and roll targets;
- :mod:`~suspkit.design.chain`: ``design(vehicle, ..., compliance=...)``, the whole chain
  of a vehicle file, the axles' compliance steer an input (the public
  ``sk.design(vehicle)``, :func:`suspkit.vehicle_design.design`, hands it over).
"""
