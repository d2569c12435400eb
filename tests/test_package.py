"""Package-level defaults."""

from __future__ import annotations

import os
import subprocess
import sys


def _threads_after_import(env_value: str | None) -> str:
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")}
    if env_value is not None:
        env["OPENBLAS_NUM_THREADS"] = env_value
    code = "import hysteroguide, os; print(os.environ['OPENBLAS_NUM_THREADS'], os.environ['OMP_NUM_THREADS'])"
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          check=True).stdout.strip()


def test_one_blas_thread_per_process_unless_the_user_says_otherwise():
    assert _threads_after_import(None) == "1 1"
    assert _threads_after_import("2") == "2 1"
