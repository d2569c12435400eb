"""Experiments at scale: sweeps and multi-seed studies on Ray Tune, parallel rollouts as Ray tasks.

Everything here wraps, never forks, the rest of the package: a sweep trial is the same :class:`Trainer` run that
``hysteroguide train`` makes, a rollout task the same episode that a serial run plays. Ray is an optional extra
(``pip install 'hysteroguide[ray]'``); every Ray call goes through :mod:`._ray`.
"""

from __future__ import annotations

from ._ray import INSTALL_HINT, RayUnavailable, ray_available

__all__ = ["INSTALL_HINT", "RayUnavailable", "ray_available"]
