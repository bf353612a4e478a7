"""Package discovery for setuptools (the metadata is in pyproject.toml).

The import layout differs from the folders in one place, fixed by the design
card: the CLI lives in ``cli/`` and the viewer in ``web/`` but import as
``suspkit.cli`` and ``suspkit.web``. Every package below ``suspkit/``, ``cli/``
and ``web/`` is found here, so a new subpackage is installed without editing a
list (``tests/test_packaging.py`` checks that each folder holding Python files
is a package).
"""

from setuptools import find_packages, setup

LAYERS = {"suspkit.cli": "cli", "suspkit.web": "web"}
"""Import name -> folder of the thin layers above the library."""


def packages() -> list[str]:
    found = find_packages(include=["suspkit", "suspkit.*"])
    for name, folder in LAYERS.items():
        found += [name] + [f"{name}.{sub}" for sub in find_packages(folder)]
    return found


if __name__ == "__main__":          # as setuptools runs it (tests import packages())
    setup(packages=packages(), package_dir={"suspkit": "suspkit", **LAYERS})
