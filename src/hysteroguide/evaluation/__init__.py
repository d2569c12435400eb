"""Evaluation: run any policy for N episodes, summarise its attempts, compare it with the expert cohort."""

from __future__ import annotations

from .compare import PAPER_RESULTS, compare_cohorts, mann_whitney
from .run import Evaluation, evaluate_policy, evaluation_seed

__all__ = ["PAPER_RESULTS", "Evaluation", "compare_cohorts", "evaluate_policy", "evaluation_seed", "mann_whitney"]
