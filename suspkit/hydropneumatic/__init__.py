"""Interconnected hydro-pneumatic suspension (seed 004): struts and fluid circuits,
their linearised mode rates, and the two-axle solid-axle 14-DOF truck."""

from suspkit.file_kinds import TRUCK_MODEL as MODEL_NAME  # ``model = "..."`` of the truck's file

__all__ = ["MODEL_NAME"]
