"""The virtual instructor: live cues and a per-step score from a trained agent and the expert cohort.

>>> cohort = ExpertCohort.from_demos(DEMOS_DIR)            # or ExpertCohort.from_trajectories(anatomy, trials)
>>> coach = Instructor(policy, cohort)
>>> opinion = CriticOpinion.from_demos(load_critic(POLICY_FILE), cohort, DEMOS_DIR)  # optional: the critic's opinion
>>> coach = Instructor(policy, cohort, critic=opinion)   # Guidance.critic, shown in the research view or if validated
>>> coach.reset(cues=FadingSchedule().cues_for_trial(1))
>>> guidance = coach.step(obs, info, action)      # every env step, with the person's action
>>> assess(trajectory, cohort).to_dict()          # after the attempt
"""

from .assess import Assessment, assess
from .cohort import CohortError, ExpertCohort
from .config import CUE_SETS, FadingSchedule, InstructorConfig
from .critic import CriticBatch, CriticConfig, CriticOpinion, CriticStep, CriticValidation
from .cues import ZONES, DirectionCue, Message
from .instructor import Guidance, Instructor
from .reference import FEATURES, ExpertReference, step_features, trajectory_features
from .replay import Said, replay

__all__ = [
    "CUE_SETS",
    "Assessment",
    "CohortError",
    "CriticBatch",
    "CriticConfig",
    "CriticOpinion",
    "CriticStep",
    "CriticValidation",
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
    "Said",
    "replay",
    "step_features",
    "trajectory_features",
]
