"""The haptic bridge end to end: a simulated 1 kHz device against `HapticBridge` on loopback.

    python benchmarks/haptic.py [--json FILE] [--seconds 60] [--motion expert|scripted] [--tissue viscoelastic]

Three processes, as with a real device: the bridge's force loop (its own process), its physics (a process the
bridge starts) and the device (this process). The device replays a hand: the commanded pose of the first trial of
the cached default expert cohort (``--motion expert``; the trial forward and then back out, so a 60 s run holds
passages and withdrawals), or the scripted insertion. Written: ``rate_hz`` (force packets per second at the
device), ``jitter_p99_ms`` (p99 of |inter-arrival - 1 ms|), ``latency_p95_ms`` (pose sent -> the force computed
from it received), ``dropped`` (force packets lost plus poses the bridge dropped), ``realtime_factor`` (physics
time / wall time while the device was connected), and the bridge's counters. Goals (issue 16): 1 kHz with p99
jitter <= 1 ms over 60 s, latency <= 2 ms p95, the physics in real time (factor >= 0.99).
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import platform
import time

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from hysteroguide._io import write_json  # noqa: E402
from hysteroguide.anatomy import AnatomyParams  # noqa: E402
from hysteroguide.devices import BridgeConfig, HapticBridge, SimulatedDevice  # noqa: E402
from hysteroguide.devices.bridge import request_realtime  # noqa: E402
from hysteroguide.devices.simulated import scripted_motion, trajectory_motion  # noqa: E402
from hysteroguide.physics import ScopePose  # noqa: E402

GOALS = {"rate_hz": 1000.0, "jitter_p99_ms": 1.0, "latency_p95_ms": 2.0, "realtime_factor": 0.99}


SMALL = AnatomyParams(target_tetrahedra=500, target_collision_triangles=1500, target_visual_faces=4000)


def _bridge_main(params: AnatomyParams, tissue: str, seconds: float, realtime: bool, ready, results) -> None:
    bridge = HapticBridge(params, port=0, tissue=tissue, config=BridgeConfig()).start()
    if realtime:  # after start(): the physics process it spawned stays an ordinary process
        why = request_realtime()
        if why:
            print(f"bridge: {why}")
    ready.put(bridge.port)
    try:
        results.put(bridge.serve(seconds))
    finally:
        bridge.close()


def _palindrome(motion, duration_s: float):
    """The motion forward over ``duration_s``, then backward (the withdrawal along the same path), repeated."""

    def pose(t: float) -> ScopePose:
        u = t % (2 * duration_s)
        return motion(u if u <= duration_s else 2 * duration_s - u)

    return pose


def _motion(kind: str, anatomy):
    if kind == "expert":
        from hysteroguide.datasets import load_demos
        from hysteroguide.experts.generate import default_demos_root

        root = default_demos_root(anatomy.params)
        if root.exists():
            traj = load_demos(root).trajectories()[0]
            return _palindrome(trajectory_motion(traj), float(traj.time_s[-1])), \
                f"expert trial ({traj.metadata.get('expert')} #{traj.metadata.get('trial')}, " \
                f"{traj.time_s[-1]:.1f} s, forward and back)"
        print("no cached default cohort ('hysteroguide demos generate' or 'make demo' makes it): "
              "using the scripted insertion")
    from hysteroguide.physics import ScriptedInsertion

    d = ScriptedInsertion(anatomy).duration_s
    return _palindrome(scripted_motion(anatomy), d), f"scripted insertion ({d:.1f} s, forward and back)"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--seconds", type=float, default=60.0, help="duration of the device's run (default 60)")
    ap.add_argument("--motion", choices=("expert", "scripted"), default="expert")
    ap.add_argument("--tissue", choices=("viscoelastic", "elastic"), default="viscoelastic")
    ap.add_argument("--realtime", action="store_true",
                    help="run the bridge's force loop and the device under SCHED_FIFO (needs root or an rtprio "
                         "limit), as a device's servo loop runs")
    ap.add_argument("--small", action="store_true",
                    help="the test-size mesh (~500 tetrahedra), whose physics keeps real time here: the loop's own "
                         "figures apart from the physics' speed")
    args = ap.parse_args()
    if not args.seconds > 0:
        ap.error("--seconds must be > 0")
    from rich.console import Console
    from rich.table import Table

    from hysteroguide.anatomy import build_anatomy
    from hysteroguide.devices import DeviceMapping

    console = Console()
    params = SMALL if args.small else AnatomyParams()
    anatomy = build_anatomy(params)
    motion, motion_name = _motion(args.motion, anatomy)
    ctx = mp.get_context("spawn")
    ready, results = ctx.Queue(), ctx.Queue()
    bridge = ctx.Process(target=_bridge_main,
                         args=(params, args.tissue, args.seconds + 3.0, args.realtime, ready, results))
    bridge.start()
    port = ready.get(timeout=600)
    time.sleep(0.5)
    console.print(f"bridge on 127.0.0.1:{port}; device: {motion_name}, {args.seconds:g} s at 1 kHz")
    device = SimulatedDevice(DeviceMapping.for_anatomy(anatomy), motion)
    poses = device.sample(args.seconds)  # before the real-time part: the hand's path read in advance
    if args.realtime and (why := request_realtime()):
        console.print(f"device: {why}")
    record = device.run(("127.0.0.1", port), args.seconds, listen_after_s=0.2, poses=poses)
    bridge_stats = results.get(timeout=60)
    bridge.join(timeout=10)
    stats = record.stats()
    stats["dropped"] = (stats["dropped"] or 0) + bridge_stats["dropped"]
    out = {"benchmark": "haptic", "machine": f"{platform.machine()}, {os.cpu_count()} cores",
           "date": time.strftime("%Y-%m-%d"), "seconds": args.seconds, "motion": motion_name,
           "tissue": args.tissue, "realtime_scheduling": args.realtime,
           "mesh": "small (~500 tetrahedra)" if args.small else "default (paper scale)",
           **{k: stats[k] for k in ("rate_hz", "jitter_p99_ms", "latency_p95_ms", "dropped",
                                                           "realtime_factor")},
           "peak_force_N": stats["peak_force_N"], "device": stats, "bridge": bridge_stats, "goals": GOALS}
    title = f"haptic bridge, {out['mesh']} mesh, {args.tissue} tissue, {out['machine']}"
    table = Table("figure", "measured", "goal", title=title)
    for key, goal in (("rate_hz", ">= 1000"), ("jitter_p99_ms", "<= 1"), ("latency_p95_ms", "<= 2"),
                      ("dropped", "0"), ("realtime_factor", ">= 0.99")):
        v = out[key]
        table.add_row(key, "-" if v is None else f"{v:.4g}", goal)
    table.add_row("bridge overruns", str(bridge_stats["overruns"]), "")
    table.add_row("physics steps", str(bridge_stats["physics_steps"]), "")
    table.add_row("peak force (N)", "-" if out["peak_force_N"] is None else f"{out['peak_force_N']:.2f}", "")
    console.print(table)
    if args.json:
        write_json(args.json, out)
        console.print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
