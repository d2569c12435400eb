"""hysteroguide: simulate, learn and teach the passage of the cervical canal in office hysteroscopy."""

import os as _os

# One thread per process, parallelism by processes (as torch.set_num_threads(1) in training). OpenBLAS (numpy's
# and scipy's) otherwise starts a worker per core that busy-waits between the many small BLAS calls of a physics
# step: measured 2026-12-18, a training run held 1.6 of the 2 cores, its scipy OpenBLAS thread at ~95 % in
# blas_thread_server, with no speed-up of the physics (68 steps/s with and without it). Set before numpy loads;
# export the variable to choose otherwise.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_var, "1")

__version__ = "0.1.0"

from . import envs as _envs  # noqa: E402,F401  (registers hysteroguide/CervicalPassage-v0)
