"""Loads on a suspension corner: the static equilibrium of the closed-loop
linkage under a tire load (:mod:`~suspkit.loads.statics`), its independent
free-body check (:mod:`~suspkit.loads.reference`), load cases from a vehicle
file (:mod:`~suspkit.loads.cases`, :mod:`~suspkit.loads.analysis`), and the
compliance of bushings and links (:mod:`~suspkit.loads.bushings`,
:mod:`~suspkit.loads.compliance`). Submodules are imported on their own so
that reading a hardpoint file's ``[bushings]`` pulls in no solver."""
