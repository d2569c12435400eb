"""``hysteroguide ensemble``: several trained policies acting as one (by their critics' vote, or by the mean of
their actions)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ._common import console, fail


def ensemble(
    policy: Annotated[list[Path], typer.Option("--policy", help="A trained policy file (RUN_DIR/policy.pt); give "
                                                                "two or more (repeat the option).")],
    out: Annotated[Path, typer.Option(help="The ensemble's policy file to write (a new file).")],
    rule: Annotated[str, typer.Option(help="vote: the member's action that their critics value most (needs policy "
                                           "files with their critic, as train writes them); mean: the mean of the "
                                           "members' actions. The vote was the better on the bank's validation "
                                           "split (README).")] = "vote",
) -> None:
    """Write one policy file that acts for several trained policies (e.g. the seeds of one training
    configuration); 'evaluate', 'play' and the trainer read it like any policy file."""
    from ..agents import PolicyError, load_policy, save_ensemble
    from ..agents.networks import ENSEMBLE_RULES

    if out.exists():
        fail(f"--out {out}: already exists; choose a new file (nothing was changed)")
    if rule not in ENSEMBLE_RULES:
        fail(f"--rule {rule!r}: choose one of {', '.join(ENSEMBLE_RULES)}")
    if out.suffix != ".pt":
        fail(f"--out {out}: a policy file ends in .pt")
    try:
        members = [load_policy(p) for p in policy]
        save_ensemble(out, members, rule)
    except PolicyError as exc:
        fail(str(exc))
    console.print(f"wrote {out}: {len(members)} policies acting as one ({rule})")
