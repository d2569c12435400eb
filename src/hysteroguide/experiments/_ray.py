"""The one adapter between hysteroguide and Ray: every ``import ray`` of the package happens here.

Ray's API moves (``tune.track.log`` → ``session.report`` → ``train.report`` → ``tune.report``; see
STYLE-new-rooms.md §3), so the rest of the package calls :func:`connect`, :func:`report`, :func:`remote` and
:func:`tuner` and never names a Ray symbol. Pinned in the ``ray`` extra (``ray[tune]>=2.60,<2.62``, ``optuna>=4``).

Network safety (stack-notes.md, "Ray"): on Linux Ray binds its gRPC ports on every interface by default. With
``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0`` in the environment before the first ``import ray`` a local instance kept
every port on 127.0.0.1 here, so :func:`ray_module` sets it (unless the user has) before importing. A local
instance is started with ``address="local"`` -- a bare ``ray.init()`` may attach to, or hang on, a stale cluster
file -- and without the dashboard.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

INSTALL_HINT = "pip install 'hysteroguide[ray]'  (ray[tune] and optuna)"


class RayUnavailable(RuntimeError):
    """Ray (the ``ray`` extra) is not installed; the message says how to install it."""


def ray_available() -> bool:
    try:
        ray_module()
    except RayUnavailable:
        return False
    return True


def ray_module():
    """``import ray`` (with the loopback setting first), or :class:`RayUnavailable`."""
    os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    os.environ.setdefault("RAY_AIR_NEW_OUTPUT", "0")  # the old reporter prints nothing at verbose=0
    os.environ.setdefault("RAY_DEDUP_LOGS", "0")
    try:
        import ray
        from ray import tune  # noqa: F401  (ray without the tune extra is not enough)
    except ImportError as exc:
        raise RayUnavailable(f"Ray is not installed ({exc.name}): {INSTALL_HINT}") from None
    return ray


class Connection:
    """A Ray instance this process uses: one it started (shut down on :meth:`close`) or one it found."""

    def __init__(self, started: bool, address: str) -> None:
        self.started, self.address = started, address

    @property
    def cpus(self) -> int:
        return int(ray_module().cluster_resources().get("CPU", 1))

    def close(self) -> None:
        if self.started:
            ray_module().shutdown()
            self.started = False

    def __enter__(self) -> Connection:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def connect(address: str | None = None, *, num_cpus: int | None = None) -> Connection:
    """Use the Ray instance already initialised in this process, else start a local one (``address`` None or
    ``"local"``: loopback only, no dashboard, ``num_cpus`` default all cores) or join the cluster at ``address``
    (``"auto"`` or ``host:port`` of a ``ray start --head``)."""
    ray = ray_module()
    if ray.is_initialized():
        return Connection(False, "existing")
    address = address or "local"
    kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False, "configure_logging": True,
                              "logging_level": "WARNING"}
    if address == "local":
        kwargs["num_cpus"] = num_cpus or os.cpu_count() or 1
    try:
        ray.init(address=address, **kwargs)
    except (ConnectionError, ValueError, RuntimeError) as exc:
        raise RayUnavailable(f"--address {address}: could not connect to Ray ({str(exc).splitlines()[0]})") from None
    return Connection(True, address)


def remote(fn: Callable[..., Any], *, num_cpus: float = 1) -> Any:
    """``fn`` as a Ray task (one CPU each by default)."""
    return ray_module().remote(num_cpus=num_cpus)(fn)


def get(refs: Any) -> Any:
    return ray_module().get(refs)


def wait_one(refs: list[Any]) -> tuple[Any, list[Any]]:
    """(the first finished ref, the refs still running)."""
    done, rest = ray_module().wait(refs, num_returns=1)
    return done[0], rest


def node_id() -> str:
    """The Ray node this process runs on (inside a task or trial)."""
    return str(ray_module().get_runtime_context().get_node_id())


def report(metrics: dict[str, Any]) -> None:
    """Report one row of metrics from inside a Tune trial."""
    from ray import tune

    tune.report(metrics)


def can_restore(experiment_dir: str) -> bool:
    """Whether ``experiment_dir`` holds a Ray Tune experiment's state (what ``Tuner.restore`` needs)."""
    ray_module()
    from ray import tune

    return bool(tune.Tuner.can_restore(experiment_dir))


def run_tune(fn: Callable[[dict[str, Any]], None], configs: list[dict[str, Any]], *, experiment_dir: str,
             dirname: Callable[[dict[str, Any]], str], max_concurrent: int | None, resume: bool) -> None:
    """Run ``fn(config)`` for every config as Ray Tune trials (one CPU each) in ``experiment_dir``; with
    ``resume``, restore that experiment and run only its unfinished or errored trials (``Tuner.restore``: for an
    unchanged spec only, STYLE-new-rooms.md §3). Returns when Tune does -- also after SIGINT, which Tune turns
    into a saved, resumable stop -- so the caller checks every trial's own result, not this call."""
    ray_module()
    from ray import tune

    trainable = tune.with_resources(fn, {"cpu": 1})
    if resume:
        if not tune.Tuner.can_restore(experiment_dir):
            raise RayUnavailable(f"--resume: {experiment_dir} holds no Ray Tune experiment to resume")
        tuner = tune.Tuner.restore(experiment_dir, trainable=trainable, resume_unfinished=True, resume_errored=True)
    else:
        parent, name = os.path.split(os.path.abspath(experiment_dir))
        tuner = tune.Tuner(
            trainable,
            param_space={"spec": tune.grid_search(configs)},
            tune_config=tune.TuneConfig(max_concurrent_trials=max_concurrent, reuse_actors=True,
                                        trial_dirname_creator=lambda trial: dirname(trial.config["spec"]),
                                        trial_name_creator=lambda trial: dirname(trial.config["spec"])),
            run_config=tune.RunConfig(storage_path=parent, name=name, verbose=0,
                                      failure_config=tune.FailureConfig(max_failures=0)),
        )
    tuner.fit()


def trial_id() -> str:
    """The id of the Tune trial this process runs (inside a trainable)."""
    from ray import tune

    return str(tune.get_context().get_trial_id())


def run_tune_search(fn: Callable[[dict[str, Any]], None], space: dict[str, tuple], constants: dict[str, Any], *,
                    experiment_dir: str, metric: str, mode: str, samples: int, seed: int,
                    max_concurrent: int | None, resume: bool) -> None:
    """``samples`` Tune trials whose parameters Optuna's TPE sampler (seeded) proposes from the results so far.

    ``space``: name -> ("choice", values) | ("uniform", low, high) | ("loguniform", low, high) | ("randint", low,
    high) | ("lograndint", low, high) (integer bounds inclusive); ``constants`` are passed to every trial as they
    are. Each trial reports ``metric`` last; its folder is ``o-<trial id>``."""
    ray_module()
    from ray import tune

    try:
        from optuna.samplers import TPESampler
        from ray.tune.search import ConcurrencyLimiter
        from ray.tune.search.optuna import OptunaSearch
    except ImportError as exc:
        raise RayUnavailable(f"search = \"optuna\" needs optuna ({exc.name}): {INSTALL_HINT}") from None
    trainable = tune.with_resources(fn, {"cpu": 1})
    if resume:
        if not tune.Tuner.can_restore(experiment_dir):
            raise RayUnavailable(f"--resume: {experiment_dir} holds no Ray Tune experiment to resume")
        tuner = tune.Tuner.restore(experiment_dir, trainable=trainable, resume_unfinished=True, resume_errored=True)
        tuner.fit()
        return
    domains = {}
    for name, (kind, *args) in space.items():
        if kind == "choice":
            domains[name] = tune.choice(list(args[0]))
        elif kind in ("randint", "lograndint"):
            domains[name] = getattr(tune, kind)(args[0], args[1] + 1)  # Tune's upper bound is exclusive
        else:
            domains[name] = getattr(tune, kind)(args[0], args[1])
    searcher = OptunaSearch(sampler=TPESampler(seed=seed), metric=metric, mode=mode)
    if max_concurrent:
        searcher = ConcurrencyLimiter(searcher, max_concurrent=max_concurrent)
    parent, name = os.path.split(os.path.abspath(experiment_dir))
    tuner = tune.Tuner(
        trainable,
        param_space={**domains, **constants},
        tune_config=tune.TuneConfig(search_alg=searcher, num_samples=samples, metric=metric, mode=mode,
                                    reuse_actors=True, trial_dirname_creator=lambda trial: f"o-{trial.trial_id}"),
        run_config=tune.RunConfig(storage_path=parent, name=name, verbose=0,
                                  failure_config=tune.FailureConfig(max_failures=0)),
    )
    tuner.fit()
