"""The virtual instructor: live cues and a per-step score from a trained agent and the expert cohort.

>>> ref = ExpertReference.from_trajectories(anatomy, demos.trajectories())
>>> coach = Instructor(policy, ref, anatomy)
>>> coach.reset(cues=FadingSchedule().cues_for_trial(1))
>>> guidance = coach.step(obs, info, action)      # every env step, with the person's action
"""

from .config import CUE_SETS, FadingSchedule, InstructorConfig
from .cues import ZONES, DirectionCue, Message
from .instructor import Guidance, Instructor
from .reference import FEATURES, ExpertReference, step_features, trajectory_features

__all__ = [
    "CUE_SETS",
    "FEATURES",
    "ZONES",
    "DirectionCue",
    "ExpertReference",
    "FadingSchedule",
    "Guidance",
    "Instructor",
    "InstructorConfig",
    "Message",
    "step_features",
    "trajectory_features",
]
