"""Evaluation: run any policy for N episodes, summarise its attempts, compare it with the expert cohort."""

from __future__ import annotations

from .run import Evaluation, evaluate_policy, evaluation_seed

__all__ = ["Evaluation", "evaluate_policy", "evaluation_seed"]
