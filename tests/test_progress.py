"""Long work shows its progress in a log too: where the output is not a terminal, the bar also prints lines."""

from __future__ import annotations

import io

from rich.console import Console
from rich.progress import TextColumn

from hysteroguide.cli._common import LoggedProgress


def _run(console: Console, every_s: float) -> str:
    with LoggedProgress(TextColumn("{task.description}"), console=console, every_s=every_s) as bar:
        task = bar.add_task("trials", total=4)
        for _ in range(4):
            bar.advance(task)
        bar.update(task, completed=4)  # no step: no line
    return console.file.getvalue()


def test_a_log_gets_a_line_per_step_throttled_and_always_the_last():
    lines = [x for x in _run(Console(file=io.StringIO(), force_terminal=False, width=100), 0.0).splitlines()
             if x.startswith("trials ")]
    assert [x.split(" after")[0] for x in lines[:4]] == ["trials 1/4", "trials 2/4", "trials 3/4", "trials 4/4"]
    throttled = _run(Console(file=io.StringIO(), force_terminal=False, width=100), 3600.0)
    assert "trials 1/4 after" in throttled and "trials 4/4 after" in throttled
    assert "trials 2/4" not in throttled and "trials 3/4" not in throttled


def test_a_terminal_gets_the_bar_alone():
    out = _run(Console(file=io.StringIO(), force_terminal=True, width=100), 0.0)
    assert "after 0:" not in out
