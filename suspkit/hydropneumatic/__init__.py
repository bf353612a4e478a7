"""Interconnected hydro-pneumatic suspension (seed 004): struts and fluid circuits,
their linearised mode rates, and the two-axle solid-axle 14-DOF truck."""

MODEL_NAME = "hydropneumatic-14dof"     # ``model = "..."`` of the truck's vehicle file
