"""What every command shares: the consoles, the common options, one-line errors (exit code 2), ``--set`` parsing,
the output folder, meshing with a spinner and the progress bars."""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from datetime import timedelta
from pathlib import Path
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, TaskID, TextColumn, TimeElapsedColumn, TimeRemainingColumn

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


class LoggedProgress(Progress):
    """A rich progress bar that, where the output is not a terminal (a log file, ``nohup``, CI), also prints a
    line as a task advances -- at most one per ``every_s`` seconds per task, and always its last step -- since rich
    draws a bar there only once, when it stops: a sweep of hours would otherwise log nothing until its end."""

    def __init__(self, *columns, every_s: float = 10.0, **kwargs) -> None:
        super().__init__(*columns, **kwargs)
        self.every_s = every_s
        self._logged: dict[TaskID, tuple[float, float]] = {}  # task -> (completed, time) of its last line

    def update(self, task_id: TaskID, **kwargs) -> None:  # type: ignore[override]
        super().update(task_id, **kwargs)
        self._log(task_id)

    def advance(self, task_id: TaskID, advance: float = 1) -> None:
        super().advance(task_id, advance)
        self._log(task_id)

    def _log(self, task_id: TaskID) -> None:
        if self.console.is_terminal:
            return
        task = next(t for t in self.tasks if t.id == task_id)
        last_done, last_t = self._logged.get(task_id, (0.0, -float("inf")))
        now = time.monotonic()
        finished = task.total is not None and task.completed >= task.total
        if task.completed == last_done or (now - last_t < self.every_s and not finished):
            return
        self._logged[task_id] = (task.completed, now)
        stats = task.fields.get("stats", "")
        total = "?" if task.total is None else f"{task.total:g}"
        self.console.print(f"{task.description} {task.completed:g}/{total} after "
                           f"{timedelta(seconds=int(task.elapsed or 0))}" + (f"  {stats}" if stats else ""),
                           markup=False, highlight=False)


def progress_bar() -> Progress:
    return LoggedProgress(TextColumn("[bold]{task.description}"), BarColumn(),
                          TextColumn("{task.completed}/{task.total}"), TimeElapsedColumn(), TimeRemainingColumn(),
                          console=console, transient=False)


def training_bar() -> Progress:
    return LoggedProgress(TextColumn("[bold]{task.description}"), BarColumn(),
                          TextColumn("{task.completed}/{task.total}"), TextColumn("{task.fields[stats]}"),
                          TimeElapsedColumn(), TimeRemainingColumn(), console=console)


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
