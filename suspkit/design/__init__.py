"""Design calculations in SI, small pure functions by topic:

- :mod:`~suspkit.design.rates`: spring / wheel / ride rates, ride frequency,
  roll stiffness, roll gradient;
- :mod:`~suspkit.design.arb`: anti-roll-bar roll stiffness, twist rate, diameter;
- :mod:`~suspkit.design.load_transfer`: banked turns, lateral load transfer, wheel loads;
- :mod:`~suspkit.design.rollover`: SSF, suspended-vehicle threshold, minimum roll stiffness;
- :mod:`~suspkit.design.understeer`: understeer gradient terms, characteristic speed, gains;
- :mod:`~suspkit.design.ride`: quarter-car modes and transmissibility;
- :mod:`~suspkit.design.sizing`: springs and bars from ride and roll targets;
- :mod:`~suspkit.design.chain`: ``design(vehicle)``, the whole chain of a vehicle file.
"""

import sys
import types


class _DesignModule(types.ModuleType):
    """``suspkit.design`` is this package and, called, the chain: the public
    ``sk.design(vehicle)`` names the package once it is imported, so calling
    the package runs :func:`suspkit.design.chain.design`."""

    def __call__(self, vehicle, targets=None, *, size=True, points=None):
        from suspkit.design.chain import design

        return design(vehicle, targets, size=size, points=points)


sys.modules[__name__].__class__ = _DesignModule
