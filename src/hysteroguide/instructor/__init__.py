"""The virtual instructor: live cues and a per-step score from a trained agent and the expert cohort.

>>> cohort = ExpertCohort.from_demos(DEMOS_DIR)            # or ExpertCohort.from_trajectories(anatomy, trials)
>>> coach = Instructor(policy, cohort)
>>> coach.reset(cues=FadingSchedule().cues_for_trial(1))
>>> guidance = coach.step(obs, info, action)      # every env step, with the person's action
>>> assess(trajectory, cohort).to_dict()          # after the attempt
"""

from .assess import Assessment, assess
from .cohort import CohortError, ExpertCohort
from .config import CUE_SETS, FadingSchedule, InstructorConfig
from .cues import ZONES, DirectionCue, Message
from .instructor import Guidance, Instructor
from .reference import FEATURES, ExpertReference, step_features, trajectory_features

__all__ = [
    "CUE_SETS",
    "Assessment",
    "CohortError",
    "ExpertCohort",
    "assess",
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
