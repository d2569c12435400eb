"""``hysteroguide trainer``: serve the web trainer (a person passes the canal in a browser)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ._common import AnatomyOpt, SetOpt, console, err, fail, load_params, progress_bar


def trainer(
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    policy: Annotated[Path | None, typer.Option(help="Policy file (policy.pt); default: the cached default agent "
                                                     "(trained once, ~15 min, when missing).")] = None,
    experts: Annotated[Path | None, typer.Option(help="Expert dataset ('demos generate --out'); default: the "
                                                      "cached default cohort (generated once when missing).")] = None,
    port: Annotated[int, typer.Option(help="Port to listen on (0: any free port).")] = 8000,
    host: Annotated[str, typer.Option(help="Address to bind; 127.0.0.1 unless you mean to serve other "
                                           "machines.")] = "127.0.0.1",
    data: Annotated[Path, typer.Option(help="Folder for the trainees' attempts (one Minari dataset per trainee) "
                                            "and their assessments.")] = Path("trainer-data"),
    max_trials: Annotated[int, typer.Option(help="Trials simulated at once (each holds one core in real "
                                                 "time).")] = 2,
    device_port: Annotated[int | None, typer.Option(
        "--device-port", help="Also let a force-feedback device drive the scope: the haptic bridge's protocol "
                              "(docs/haptic-bridge.md) on udp://127.0.0.1:PORT (loopback only; 0: any free "
                              "port). While it sends poses it drives the trial, the keyboard otherwise. Default: "
                              "off.")] = None,
    device_max_force_n: Annotated[float, typer.Option(
        "--device-max-force-n", help="Largest force sent to the device, N (with --device-port).")] = 12.0,
    device_realtime: Annotated[bool, typer.Option(
        "--device-realtime", help="Run the device's force loop under the real-time FIFO scheduler (needs root or "
                                  "an rtprio limit; with --device-port): steady 1 kHz beside busy trials.")] = False,
) -> None:
    """Serve the web trainer: prints 'hysteroguide trainer: http://127.0.0.1:PORT/?token=TOKEN' when ready."""
    from ..app.config import TrainerConfig
    from ..devices import BridgeConfig

    if device_port is not None and not 0 <= device_port <= 65535:
        fail(f"--device-port {device_port}: must be in [0, 65535]")
    if device_realtime and device_port is None:
        fail("--device-realtime: needs --device-port (it is the device's force loop that runs in real time)")
    try:
        bridge_config = BridgeConfig(max_force_n=device_max_force_n)
    except ValueError as exc:
        fail(str(exc).replace("BridgeConfig.max_force_n", "--device-max-force-n"))
    params = load_params(anatomy, set_)
    for path, what in ((policy, "--policy"), (experts, "--experts")):
        if path is not None and not path.exists():
            fail(f"{what} {path}: not found")
    if data.exists() and not data.is_dir():
        fail(f"--data {data}: exists and is not a folder")
    try:
        config = TrainerConfig(data_dir=data, host=host, port=port, max_active_trials=max_trials)
    except ValueError as exc:
        fail(str(exc))
    try:
        import fastapi  # noqa: F401
        import uvicorn  # noqa: F401
    except ImportError:
        fail("the web trainer needs the 'app' extra: pip install 'hysteroguide[app]'")
    if not config.loopback:
        err.print(f"[bold yellow]warning:[/] binding {host}: other machines on the network can reach the trainer "
                  "(the token is still required)")
    from ..agents.policy import PolicyError
    from ..anatomy import AnatomyError
    from ..app.serve import build_resources, serve
    from ..instructor import CohortError

    with progress_bar() as bar:
        tasks: dict[str, int] = {}

        def report(stage: str, info: dict) -> None:
            if stage == "note":
                console.print(info["text"])
                return
            if stage == "anatomy":
                console.print("Meshing the anatomy (cached after the first time)…")
                return
            total = {"cohort": 25}.get(stage, info.get("total"))
            if stage not in tasks:
                label = {"cohort": "Expert cohort (once)", "pretrain": "Agent: pretraining (once)",
                         "episode": "Agent: training episodes (once)"}.get(stage, stage)
                tasks[stage] = bar.add_task(label, total=total)
            if stage == "pretrain":
                bar.update(tasks[stage], completed=info.get("done", 0), total=total)
            else:
                bar.advance(tasks[stage])

        try:
            resources = build_resources(params, config, policy=policy, experts=experts, progress=report)
        except (PolicyError, CohortError, AnatomyError, ValueError) as exc:
            fail(str(exc))
        except RuntimeError as exc:
            fail(f"meshing failed for these parameters: {exc}")
    if device_port is not None:
        from ..app.device import TrainerDevice
        from ..devices import BridgeError

        try:
            resources.device = TrainerDevice(resources.anatomy, port=device_port, config=bridge_config,
                                             realtime=device_realtime).start()
        except BridgeError as exc:
            fail(f"--device-port {device_port}: {exc}")
        console.print(f"haptic device: udp://127.0.0.1:{resources.device.port} (the bridge's protocol, "
                      f"docs/haptic-bridge.md; force loop {bridge_config.loop_rate_hz:g} Hz, max "
                      f"{bridge_config.max_force_n:g} N)", highlight=False)
        if device_realtime and (why := resources.device.endpoint.realtime_refused):
            err.print(f"[bold yellow]warning:[/] {why}")
    data.mkdir(parents=True, exist_ok=True)

    def ready(url: str) -> None:
        print(f"hysteroguide trainer: {url}", flush=True)

    try:
        serve(resources, ready)
    except OSError as exc:
        fail(f"--port {port}: cannot listen on {host}:{port} ({exc.strerror or exc})")
    except KeyboardInterrupt:
        pass
    finally:
        if resources.device is not None:
            resources.device.close()
