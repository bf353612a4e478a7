"""The ``[bushings]`` of a corner, for the loads package: the typed data live
in :mod:`suspkit.compliances` (below :mod:`suspkit.hardpoints`); this module
names them where the loads read them."""

from suspkit.compliances import (  # noqa: F401 (the loads' names for them)
    BUSHING_KEYS,
    LINK_KEYS,
    MAX_RATE,
    Bushing,
    Compliances,
    compliances_of,
    read_compliances,
)
