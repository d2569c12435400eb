"""The record of what a figure was computed with, and what differs between two records."""

from importlib import metadata

import numpy as np

from hysteroguide import __version__
from hysteroguide.provenance import NUMERICAL_PACKAGES, differences, environment


def test_the_environment_names_the_installed_numerical_stack():
    env = environment()
    assert env["hysteroguide"] == __version__
    assert set(env["packages"]) == set(NUMERICAL_PACKAGES)
    assert env["packages"]["numpy"] == metadata.version("numpy") == np.__version__
    assert env["cores"] >= 1 and env["numba_cpu"]  # numba is a dependency: its target CPU is known
    assert differences(env, environment()) == []


def test_differences_name_each_changed_package_and_field():
    a = {"python": "3.11.9", "cpu": "X", "packages": {"numpy": "2.4.6", "gmsh": "4.15.2", "torch": "2.13.0"}}
    b = {"python": "3.11.9", "cpu": "Y", "packages": {"numpy": "2.5.5", "gmsh": "4.15.2", "scipy": "1.17.1"}}
    assert differences(a, b) == ["cpu: X → Y", "numpy: 2.4.6 → 2.5.5", "scipy: None → 1.17.1",
                                 "torch: 2.13.0 → None"]
    assert differences(None, b) == ["environment: not recorded before"]
    assert differences(a, None) == ["environment: not recorded now"]
    assert differences(None, None) == []
