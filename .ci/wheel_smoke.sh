#!/usr/bin/env bash
# A regular (non-editable) install, as a user gets it: build the wheel, install it
# with its dependencies into a fresh virtual environment (no site packages of this
# machine, so nothing of the source tree or an editable install can stand in for a
# missing package), and run each command family from a folder outside the tree.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python -m pip wheel -q --no-deps -w "$work/dist" "$root"
python -m venv "$work/venv"
"$work/venv/bin/python" -m pip install -q "$(ls "$work"/dist/suspkit-*.whl)[study]"
cp "$root"/hardpoints/*.toml "$work/"
cd "$work"
export NUMBA_CACHE_DIR="$work/numba"
sk="$work/venv/bin/suspkit"
run() { echo "+ suspkit $*"; "$sk" "$@" > "$work/last.log" 2>&1 || { cat "$work/last.log"; exit 1; }; }
run --version
run validate ecoprt.toml
run design ecoprt.toml --out design.json
run sweep ecoprt_front.toml --out sweep
run loads ecoprt_front.toml --vehicle ecoprt.toml --out loads
run kc ecoprt_front_bushed.toml --out kc
run simulate ghike_shim.toml --maneuver ramp-steer --out sim14
run simulate heavy_truck.toml --maneuver sine-slalom --steer-deg 2 --model heavy-6dof-m2 --out heavy
run simulate hydropneumatic_truck.toml --maneuver steady-turn --out hydro
cat > study.toml <<'TOML'
vehicle = "ecoprt.toml"
axle = "front"
mode = "optimize"
[sweep]
bump_mm = [-20, 20]
steps = 3
[[variable]]
points = "uca_outer"
axis = "z"
bounds_mm = [-15, 15]
[[target]]
column = "camber_deg"
travel_mm = [-20, 20]
value = -1.0
tolerance = 0.05
TOML
# exit 3 is a study that ran and did not meet its target: the install works either way
echo "+ suspkit study study.toml --out study"
"$sk" study study.toml --out study > "$work/last.log" 2>&1 || [ $? -eq 3 ] || { cat "$work/last.log"; exit 1; }
"$work/venv/bin/python" - <<'PY'
import importlib, pkgutil, suspkit
names = [m.name for m in pkgutil.walk_packages(suspkit.__path__, "suspkit.")]
for name in names:
    if name.endswith("__main__"):
        continue
    importlib.import_module(name)
print(f"wheel smoke: {len(names)} modules import from the installed wheel")
PY
echo "wheel smoke passed"
