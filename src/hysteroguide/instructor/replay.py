"""What the instructor would have said during a recorded attempt: a stored episode (its observations and actions
at the policy rate, as every demonstration dataset keeps them) replayed through :class:`~.instructor.Instructor`.

The instructor never drives, so a replay gives exactly the guidance of the live attempt, step by step (the
person's executed action is the recorded one). Used to calibrate a message rule on the expert cohort (how often
the experts themselves would be told something: the rule's false alarms), before any novice is looked at
(``benchmarks/instructor_expert_messages.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .instructor import Instructor


@dataclass(frozen=True)
class Said:
    time_s: float
    key: str
    rule: str


def replay(instructor: Instructor, observations: np.ndarray, actions: np.ndarray, *, cues: str = "all"
           ) -> list[Said]:
    """Every new message of the attempt (``observations`` (T+1, 12): the reset observation and one per step;
    ``actions`` (T, 5)), at the instructor's policy rate."""
    obs = np.asarray(observations, dtype=np.float64)
    act = np.asarray(actions, dtype=np.float64)
    if obs.ndim != 2 or act.ndim != 2 or len(obs) != len(act) + 1:
        raise ValueError(f"observations must have one row more than actions, got {obs.shape} and {act.shape}")
    instructor.reset(cues)
    out = []
    for k in range(len(act)):
        g = instructor.step(obs[k + 1], {"time_s": (k + 1) * instructor.dt}, act[k])
        if g.message_new and g.message is not None:
            out.append(Said(g.time_s, g.message.key, g.message.rule))
    return out
