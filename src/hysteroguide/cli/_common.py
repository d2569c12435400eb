"""What every command shares: the consoles, the common options, one-line errors (exit code 2), ``--set`` parsing,
the output folder, meshing with a spinner and the progress bars."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from ..anatomy import AnatomyError, AnatomyParams

console = Console()
err = Console(stderr=True)

AnatomyOpt = Annotated[
    Path | None, typer.Option("--anatomy", help="TOML file with an \\[anatomy] table (see examples/).")
]
SetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override one anatomy field, e.g. --set flexion_angle_deg=150 (repeatable)."),
]
OutOpt = Annotated[Path, typer.Option("--out", help="Output folder (created if missing).")]
AddressOpt = Annotated[str | None, typer.Option(
    "--address", help="Run the episodes as Ray tasks on this Ray instance: 'local' starts a loopback-only one "
                      "(--workers CPUs, default all cores), 'auto' or HOST:PORT joins a running cluster (hysteroguide "
                      "installed on every node). Needs the ray extra; the results equal the serial run's. Without "
                      "it, --workers runs a process pool on this machine.")]
EpisodeWorkersOpt = Annotated[int, typer.Option(
    help="Episodes at once: 0 or 1 one after another in this process; N > 1 a pool of N processes, or with "
         "--address at most N Ray tasks (0: one per CPU of the instance). The results are the same either way.")]


def fail(message: str) -> NoReturn:
    err.print(f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True)  # '[ray]' is no markup
    raise typer.Exit(2)


def load_params(anatomy: Path | None, overrides: list[str] | None) -> AnatomyParams:
    try:
        params = AnatomyParams.from_toml(anatomy) if anatomy is not None else AnatomyParams()
        changes: dict[str, float | int] = {}
        for item in overrides or []:
            key, sep, raw = item.partition("=")
            if not sep:
                raise AnatomyError(f"--set {item!r} must look like field=value")
            try:
                value: float | int = int(raw) if raw.strip().lstrip("-").isdigit() else float(raw)
            except ValueError:
                raise AnatomyError(f"--set {key}={raw!r}: value must be a number") from None
            changes[key.strip()] = value
        return params.replace(**changes) if changes else params
    except AnatomyError as exc:
        fail(str(exc))


def prepare_out(out: Path) -> Path:
    if out.exists() and not out.is_dir():
        fail(f"--out {out}: exists and is not a folder")
    out.mkdir(parents=True, exist_ok=True)
    return out


def build(params: AnatomyParams):
    """Mesh ``params`` (cached after the first time) under a spinner; a meshing failure is a one-line error."""
    from ..anatomy import build_anatomy

    with console.status("Meshing the anatomy with gmsh (cached after the first time)…"):
        try:
            return build_anatomy(params)
        except RuntimeError as exc:
            fail(f"meshing failed for these parameters: {exc}")


def load_cohort(experts: Path | None):
    """The expert cohort of ``--experts`` (default: the cached default cohort); a missing or bad one is a one-line
    error (exit 2)."""
    from ..instructor import CohortError, ExpertCohort

    if experts is None:
        from ..experts.generate import default_demos_root

        experts = default_demos_root(AnatomyParams())
        if not experts.exists():
            fail("no expert cohort: pass --experts DEMOS (make one with 'hysteroguide demos generate --out DEMOS')")
    try:
        return experts, ExpertCohort.from_demos(experts)
    except (CohortError, AnatomyError) as exc:
        fail(f"--experts {experts}: {exc}")


def progress_bar() -> Progress:
    return Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                    TimeElapsedColumn(), TimeRemainingColumn(), console=console, transient=False)


def training_bar() -> Progress:
    return Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                    TextColumn("{task.fields[stats]}"), TimeElapsedColumn(), TimeRemainingColumn(), console=console)


def check_address(address: str | None) -> None:
    """A one-line error (exit 2) when ``--address`` is given and Ray is not installed."""
    from ..experiments import INSTALL_HINT, ray_available

    if address is not None and not ray_available():
        fail(f"--address {address}: Ray is not installed: {INSTALL_HINT}")


@contextmanager
def rollouts(address: str | None, workers: int) -> Iterator:
    """The episode mapper of ``--address``/``--workers`` (None: serial, in this process), connected for the
    ``with`` block; a missing or unreachable Ray is a one-line error (exit 2)."""
    from ..experiments import RayUnavailable
    from ..experiments.rollouts import rollout_mapper

    check_address(address)
    with ExitStack() as stack:
        try:
            mapper = stack.enter_context(rollout_mapper(address, workers))
        except RayUnavailable as exc:
            fail(str(exc) if str(exc).startswith("--address") else f"--address {address}: {exc}")
        yield mapper


def read_bank_split(option: str, split: str, set_: list[str] | None, size: int | None):
    """(spec, built split) of ``--OPTION SPLIT``: the bank of ``--set`` (its mesh fields, as when it was built; the
    default bank without) at the hidden ``--bank-size``; a bad name or an unbuilt split is a one-line error."""
    from ..anatomy.bank import DEFAULT_BANK, SPLITS, BankError, BankSpec, read_split

    if split not in SPLITS:
        fail(f"{option} {split!r}: choose one of {', '.join(SPLITS)}")
    spec = BankSpec(base=load_params(None, set_)) if set_ else DEFAULT_BANK
    if size is not None:
        spec = spec.with_size(split, size)
    try:
        return spec, read_split(split, spec)
    except BankError as exc:
        fail(f"{option} {split}: {exc}")
