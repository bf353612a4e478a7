"""Hydro-pneumatic struts and the fluid circuits joining them, as components below
every vehicle model: the circuit physics (:mod:`~suspkit.struts.circuit`), its
linearised mode rates (:mod:`~suspkit.struts.modes`), the ``[circuit]`` table of a
vehicle file and the struts at the static state (:mod:`~suspkit.struts.suspension`)
and the compiled strut forces a model's right-hand side calls
(:mod:`~suspkit.struts.network`). Imports no vehicle model (``dynamics``,
``hydropneumatic``, ``heavy``): they import it."""
