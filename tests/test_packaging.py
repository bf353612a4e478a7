"""Every folder of the library and its layers is an installed package: setup.py
finds packages by their ``__init__.py``, so a folder of Python files without one
would be left out of the wheel (``suspkit.loads`` once was). The wheel itself is
built and run from outside the tree by ``.ci/wheel_smoke.sh`` in CI."""

from __future__ import annotations

import runpy
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LAYERS = {"suspkit": ROOT / "suspkit", "suspkit.cli": ROOT / "cli", "suspkit.web": ROOT / "web"}


def _installed_packages() -> set[str]:
    namespace = runpy.run_path(str(ROOT / "setup.py"), run_name="suspkit_setup")
    return set(namespace["packages"]())


def _package_folders() -> set[str]:
    found = set()
    for name, root in LAYERS.items():
        for folder in [root, *(p for p in root.rglob("*") if p.is_dir())]:
            if "__pycache__" in folder.parts or not any(folder.glob("*.py")):
                continue
            rel = folder.relative_to(root).parts
            found.add(".".join((name, *rel)))
    return found


def test_every_folder_with_python_files_is_a_package():
    missing = [f for f in _package_folders()
               if not (ROOT / Path(*_folder_parts(f)) / "__init__.py").exists()]
    assert not missing, f"folders without __init__.py (left out of the wheel): {missing}"


def _folder_parts(package: str) -> tuple[str, ...]:
    for name, root in sorted(LAYERS.items(), key=lambda kv: -len(kv[0])):
        if package == name or package.startswith(name + "."):
            rest = package[len(name):].strip(".")
            return (root.name, *(rest.split(".") if rest else ()))
    raise AssertionError(package)


def test_setup_installs_every_package_folder():
    assert _package_folders() <= _installed_packages()
    assert {"suspkit.loads", "suspkit.heavy", "suspkit.cli", "suspkit.web"} <= \
        _installed_packages()
