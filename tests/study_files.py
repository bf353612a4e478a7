"""Study files for the tests: a study text written beside copies of the
seed-002 vehicle (EcoPRT) and its corner files."""

import shutil
import textwrap
from pathlib import Path

HP = Path(__file__).resolve().parent.parent / "hardpoints"

#: a study of the vehicle's front axle over a short, three-state bump sweep
VEHICLE_HEAD = '''
vehicle = "ecoprt.toml"
axle = "front"
mode = "optimize"
[sweep]
bump_mm = [-20, 20]
steps = 3
'''
#: three variables of the front corner: a ball-joint height, the tie rod's
#: inner end sideways, the lower arm's pivot axis turned about its front pivot
VARIABLES = '''
[[variable]]
points = "uca_outer"
axis = "z"
bounds_mm = [-15, 15]
[[variable]]
points = "tie_rod_inner"
axis = "y"
bounds_mm = [-10, 10]
[[variable]]
points = ["lca_front", "lca_rear"]
rotate = "z"
about = "lca_front"
bounds_deg = [-3, 3]
'''


def vehicle_study(folder: Path, text: str) -> Path:
    """``folder/study.toml`` holding ``text`` (dedented), the vehicle files beside it."""
    for name in ("ecoprt.toml", "ecoprt_front.toml", "ecoprt_rear.toml"):
        shutil.copy(HP / name, folder / name)
    path = folder / "study.toml"
    path.write_text(textwrap.dedent(text))
    return path
