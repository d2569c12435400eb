"""``hysteroguide haptic``: serve the haptic bridge (a device sends the hand pose, gets the force to render)."""

from __future__ import annotations

import ipaddress
from typing import Annotated

import typer

from ._common import AnatomyOpt, SetOpt, console, err, fail, load_params


def haptic(
    anatomy: AnatomyOpt = None,
    set_: SetOpt = None,
    port: Annotated[int, typer.Option(help="UDP port to listen on (0: any free port).")] = 9100,
    host: Annotated[str, typer.Option(help="Address to bind; 127.0.0.1 unless the device's driver runs on "
                                           "another machine.")] = "127.0.0.1",
    tissue: Annotated[str, typer.Option(help="FEM tissue model: viscoelastic (the default) or elastic.")]
    = "viscoelastic",
    tissue_set: Annotated[str, typer.Option(help="Prony set of the viscoelastic tissue: low, central, "
                                                 "high.")] = "central",
    max_force_n: Annotated[float, typer.Option("--max-force-n", help="Largest force sent to the device, N.")]
    = 12.0,
    rate_hz: Annotated[float, typer.Option("--rate-hz", help="Force-loop rate, Hz (100-10000).")] = 1000.0,
    timeout_ms: Annotated[float, typer.Option("--timeout-ms", help="Zero force when no pose arrived for this "
                                                                   "long, ms.")] = 50.0,
    duration_s: Annotated[float | None, typer.Option("--duration-s", help="Stop after this many seconds "
                                                                          "(default: until Ctrl-C).")] = None,
    realtime: Annotated[bool, typer.Option("--realtime", help="Run the force loop under the real-time FIFO "
                                                              "scheduler (needs root or an rtprio limit): "
                                                              "sub-ms jitter on a busy machine.")] = False,
) -> None:
    """Serve the haptic bridge on HOST:PORT (UDP; protocol in docs/haptic-bridge.md) on the default anatomy."""
    from ..devices import BridgeConfig, BridgeError, HapticBridge
    from ..devices.bridge import request_realtime
    from ..physics.tissue import PRONY_SETS, TISSUE_MODELS

    if tissue not in TISSUE_MODELS:
        fail(f"--tissue {tissue!r}: allowed values are {', '.join(TISSUE_MODELS)}")
    if tissue_set not in PRONY_SETS:
        fail(f"--tissue-set {tissue_set!r}: allowed values are {', '.join(PRONY_SETS)}")
    if not 0 <= port <= 65535:
        fail(f"--port {port}: must be in [0, 65535]")
    try:
        loopback = ipaddress.ip_address(host).is_loopback
    except ValueError:
        fail(f"--host {host!r}: must be an IPv4 address such as 127.0.0.1")
    if duration_s is not None and not duration_s > 0:
        fail(f"--duration-s {duration_s:g} must be > 0")
    try:
        config = BridgeConfig(max_force_n=max_force_n, loop_rate_hz=rate_hz, pose_timeout_s=timeout_ms * 1e-3)
    except ValueError as exc:
        names = {"max_force_n": "--max-force-n", "loop_rate_hz": "--rate-hz", "pose_timeout_s": "--timeout-ms (s)"}
        message = str(exc)
        for field, option in names.items():
            message = message.replace(f"BridgeConfig.{field}", option)
        fail(message)
    params = load_params(anatomy, set_)
    if not loopback:
        err.print(f"[bold yellow]warning:[/] binding {host}: other machines can send poses to the bridge")
    from ..anatomy import AnatomyError

    try:
        with console.status("Meshing the anatomy (cached) and starting the physics…"):
            bridge = HapticBridge(params, host=host, port=port, tissue=tissue, tissue_set=tissue_set,
                                  config=config).start()
    except (BridgeError, AnatomyError) as exc:
        fail(str(exc))
    except RuntimeError as exc:
        fail(f"meshing failed for these parameters: {exc}")
    if realtime and (why := request_realtime()):  # after start(): the physics process stays an ordinary one
        err.print(f"[bold yellow]warning:[/] {why}")
    console.print(f"hysteroguide haptic: udp://{bridge.host}:{bridge.port} ({tissue} tissue, force loop "
                  f"{rate_hz:g} Hz, max {max_force_n:g} N); Ctrl-C stops")

    def show(s: dict) -> None:
        rtf = s["realtime_factor"]
        console.print(f"client {s['client'] or '-'}  force {s['force_n']:5.2f} N  physics {s['physics_time_s']:7.2f} s"
                      f"  real time x{rtf:.2f}" if rtf is not None else
                      f"client {s['client'] or '-'}  waiting for poses", highlight=False)

    try:
        stats = bridge.serve(duration_s, on_status=show, status_every_s=2.0)
    except BridgeError as exc:
        fail(str(exc))
    finally:
        bridge.close()
    console.print(f"stopped: {stats['ticks']} ticks, {stats['sent']} forces sent, {stats['accepted']} poses "
                  f"accepted, {stats['dropped']} dropped, {stats['overruns']} overruns")
    raise typer.Exit(0)
