"""The ``hysteroguide`` command: thin wrappers that parse options and call the rooms of the package.

Bad input (a parameter out of range, an unreadable file, a missing optional extra) prints one line on stderr
and exits with code 2 before anything is written.

One module per command group; this one builds ``app`` and registers the commands in the order ``--help`` shows
them. Heavy modules (torch, gmsh, the physics) are imported inside the commands, so startup stays quick.
"""

from __future__ import annotations

import typer

from .. import __version__
from . import (
    anatomy,
    assess,
    demos,
    ensemble,
    evaluate,
    haptic,
    instructor,
    reproduce,
    simulate,
    sweep,
    train,
    trainer,
)
from ._common import console, fail, load_params

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="hysteroguide: simulate, learn and teach the passage of the cervical canal in office hysteroscopy.",
)


@app.command()
def version() -> None:
    """Print the package version."""
    console.print(__version__)


app.add_typer(anatomy.anatomy_app, name="anatomy")
app.command()(simulate.simulate)
app.command()(simulate.metrics)
app.add_typer(demos.demos_app, name="demos")
app.command()(train.train)
app.command()(ensemble.ensemble)
app.command()(evaluate.play)
app.command()(evaluate.evaluate)
app.command()(reproduce.reproduce)
app.command("assess")(assess.assess_cmd)
app.add_typer(instructor.instructor_app, name="instructor")
app.command()(trainer.trainer)
app.command()(haptic.haptic)
app.command()(sweep.sweep)


def main() -> None:  # pragma: no cover - console entry point
    app()


__all__ = ["app", "fail", "load_params", "main"]
