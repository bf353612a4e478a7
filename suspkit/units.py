"""Physical constants and unit conversions, in one place.

Files and reports use mm, deg, km/h and g; everything computed inside is SI
(m, rad, m/s, m/s^2). Convert with the factors here (a value in file units
times ``M_PER_MM`` is in m, and so on), so that one constant is written once.
"""

from __future__ import annotations

G_M_S2 = 9.81            # standard gravity as seeds 000-002 use it, m/s^2
M_PER_MM = 1e-3          # mm -> m
MM_PER_M = 1e3           # m -> mm
M_S_PER_KMH = 1.0 / 3.6  # km/h -> m/s
PA_PER_GPA = 1e9         # GPa -> Pa

# Name suffix -> unit as people read it (the contract's unit-suffixed names,
# interface.md section 3); longest suffixes first so that "_deg_per_g" wins over "_g".
SUFFIX_UNITS = (
    ("_deg_per_deg", "deg/deg"), ("_deg_per_mm", "deg/mm"), ("_deg_per_m", "deg/m"),
    ("_deg_per_g", "deg/g"), ("_N_s_per_m", "N s/m"), ("_Nm_s_per_rad", "N m s/rad"),
    ("_Nm_per_rad", "N m/rad"),
    ("_Nm_per_deg", "N m/deg"), ("_N_per_deg", "N/deg"), ("_N_per_m", "N/m"),
    ("_N_per_g", "N/g"), ("_m_per_s", "m/s"), ("_kgm2", "kg m^2"), ("_deg_s", "deg/s"),
    ("_m_s2", "m/s^2"), ("_m_s", "m/s"), ("_hz", "Hz"), ("_kmh", "km/h"), ("_pct", "%"),
    ("_deg", "deg"), ("_rad", "rad"), ("_mm", "mm"), ("_kg", "kg"), ("_MPa", "MPa"), ("_Pa", "Pa"),
    ("_N", "N"), ("_g", "g"), ("_m", "m"), ("_s", "s"),
)


def unit_of(name: str) -> str:
    """The unit a unit-suffixed name carries (``"track_mm"`` -> ``"mm"``), ``""``
    for a dimensionless name."""
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return ""
