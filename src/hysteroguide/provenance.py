"""What a measured figure was computed with: the numerical stack's versions and the machine.

The simulated tissue is deterministic for one build of the stack on one machine, but not across them: a mesh from
another gmsh release, a numba build that vectorises a reduction differently for another CPU, or another BLAS in
numpy/scipy move the contact forces in their last digits, and a 30 s passage amplifies those to percent. On
2026-12-25 the instructor study's no-cue attempts came out 1-3 % off those of the study the day before at the same
times (README, issue 10), after the virtual environment had been reinstalled without a record of what it held
before. So results that are compared across sessions (the instructor study, ``evaluate``) carry
:func:`environment`, ``make setup`` installs the versions of ``constraints.txt``, and :func:`differences` names
what changed between two records.
"""

from __future__ import annotations

import os
import platform
import sys
from importlib import metadata
from typing import Any

from . import __version__

# The packages whose release can change a number the simulator, the agents or the metrics compute.
NUMERICAL_PACKAGES = ("numpy", "scipy", "numba", "llvmlite", "gmsh", "meshio", "torch", "gymnasium")


def _cpu_model() -> str | None:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or None


def _numba_target() -> str | None:
    """The CPU name numba compiles for (its instruction set follows it), or None without llvmlite."""
    try:
        from llvmlite import binding

        return str(binding.get_host_cpu_name())
    except Exception:  # llvmlite missing or unusable: the record says so rather than failing a run
        return None


def environment() -> dict[str, Any]:
    """A JSON-ready record: hysteroguide's and Python's versions, each of :data:`NUMERICAL_PACKAGES` (None when not
    installed), the operating system, the CPU model, the CPU numba compiles for and the number of cores."""
    packages: dict[str, str | None] = {}
    for name in NUMERICAL_PACKAGES:
        try:
            packages[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            packages[name] = None
    return {"hysteroguide": __version__, "python": platform.python_version(),
            "implementation": sys.implementation.name, "system": f"{platform.system()} {platform.release()}",
            "machine": platform.machine(), "cpu": _cpu_model(), "numba_cpu": _numba_target(),
            "cores": os.cpu_count(), "packages": packages}


def differences(a: dict[str, Any] | None, b: dict[str, Any] | None) -> list[str]:
    """What differs between two :func:`environment` records, one ``"field: A → B"`` line each (packages by name);
    a missing record is one line saying so. Empty when they are the same."""
    if not a or not b:
        return [] if a == b else ["environment: not recorded" + (" before" if not a else " now")]
    out = []
    for key in sorted(set(a) | set(b)):
        if key == "packages":
            pa, pb = a.get(key) or {}, b.get(key) or {}
            out += [f"{name}: {pa.get(name)} → {pb.get(name)}" for name in sorted(set(pa) | set(pb))
                    if pa.get(name) != pb.get(name)]
        elif a.get(key) != b.get(key):
            out.append(f"{key}: {a.get(key)} → {b.get(key)}")
    return out
