"""Web trainer under load: many loopback clients, valid and malformed messages, for a bounded time.

    python benchmarks/trainer_load.py [--clients 50] [--seconds 60] [--json FILE]

The server is the real command (``hysteroguide trainer --port 0``, its own process, small anatomy, an untrained
actor and a scripted stand-in cohort: this measures the server, not the agent). Each client connects with the
token and a unique trainee name and, for ``--seconds``: starts a trial (two run at a time; the others are told
the trainer is busy), streams input at 30 Hz and acknowledges frames, and now and then sends a malformed message
(bad JSON, wrong types, NaN, an oversized message, an unknown type), after which the server must close that
connection (1008/1009) and the client reconnects. Checked: the server process stays alive and answers
``/healthz``; no frame or message reaches a client that is not its own (every frame header names its trainee);
no server error closes (1011); the server's memory (RSS) at the end against after the warm-up.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import platform
import random
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from _trainer_common import SMALL, small_demos  # noqa: E402
from hysteroguide._io import write_json  # noqa: E402
from hysteroguide.app.protocol import decode_frame  # noqa: E402

MALFORMED = ["{not json", '{"type":"input","axes":"fast","seq":1}', '{"type":"input","axes":[NaN,0,0,0,0],"seq":1}',
             '{"type":"fly"}', '{"type":"ack","seq":1}' + " " * 20_000, '{"type":"start","trainee":""}']


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


async def client(i: int, url: str, deadline: float, tally: dict) -> None:
    import websockets

    base, token = url.split("/?token=")
    ws_url = base.replace("http://", "ws://") + f"/ws?token={token}"
    origin = base
    name = f"client{i:02d}"
    rng = random.Random(i)
    while time.monotonic() < deadline:
        try:
            async with websockets.connect(ws_url, origin=origin, max_size=2**24, open_timeout=30) as ws:
                tally["connections"] += 1
                await ws.send(json.dumps({"type": "start", "trainee": name, "cues": "all"}))
                seq = 0
                bad_at = time.monotonic() + rng.uniform(2.0, 8.0)
                next_input = time.monotonic()
                while time.monotonic() < deadline:
                    now = time.monotonic()
                    if now >= bad_at:
                        await ws.send(rng.choice(MALFORMED))
                        tally["malformed_sent"] += 1
                        bad_at = float("inf")
                    if now >= next_input:
                        seq += 1
                        await ws.send(json.dumps({"type": "input", "axes": [rng.uniform(-1, 1), 0, 0, 0, 0],
                                                  "seq": seq, "t_ms": time.time() * 1e3}))
                        next_input = now + 1 / 30
                    try:
                        msg = await asyncio.wait_for(ws.recv(), timeout=1 / 30)
                    except TimeoutError:
                        continue
                    if isinstance(msg, bytes):
                        header, _ = decode_frame(msg)
                        tally["frames"] += 1
                        if header.get("trainee") != name:
                            tally["crosstalk"] += 1
                        await ws.send(json.dumps({"type": "ack", "seq": header["seq"]}))
                    else:
                        d = json.loads(msg)
                        tally[f"msg_{d['type']}"] = tally.get(f"msg_{d['type']}", 0) + 1
                        if d["type"] == "trial_started" and d["trainee"] != name:
                            tally["crosstalk"] += 1
                        if d["type"] == "trial_end":
                            await ws.send(json.dumps({"type": "start", "trainee": name, "cues": "all"}))
        except websockets.ConnectionClosed as exc:
            code = exc.rcvd.code if exc.rcvd is not None else None
            tally[f"closed_{code}"] = tally.get(f"closed_{code}", 0) + 1
        except (TimeoutError, OSError) as exc:
            tally["connect_errors"] += 1
            tally.setdefault("errors", []).append(type(exc).__name__)
            await asyncio.sleep(0.5)


async def drive(url: str, n: int, seconds: float, pid: int) -> dict:
    tally = {"connections": 0, "frames": 0, "crosstalk": 0, "malformed_sent": 0, "connect_errors": 0}
    deadline = time.monotonic() + seconds
    samples = []

    async def sample() -> None:
        t0 = time.monotonic()
        while time.monotonic() < deadline:
            samples.append((time.monotonic() - t0, rss_mb(pid)))
            await asyncio.sleep(1.0)

    await asyncio.gather(sample(), *(client(i, url, deadline, tally) for i in range(n)))
    tally["rss_mb"] = samples
    return tally


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    from rich.console import Console
    from rich.table import Table

    from hysteroguide.agents.networks import TanhGaussianPolicy
    from hysteroguide.agents.policy import save_policy

    work = Path(tempfile.mkdtemp(prefix="hg-trainer-load-"))
    policy = work / "untrained.pt"
    save_policy(policy, TanhGaussianPolicy(12, 5, (16, 16)), obs_dim=12, act_dim=5, hidden_sizes=(16, 16),
                log_std_bounds=(-20.0, 2.0), env_settings={})
    demos = small_demos(work / "demos")
    sets = [f"--set={k}={getattr(SMALL, k)}" for k in ("target_tetrahedra", "target_collision_triangles",
                                                         "target_visual_faces")]
    proc = subprocess.Popen([sys.executable, "-m", "hysteroguide.cli", "trainer", "--port", "0", "--policy",
                             str(policy), "--experts", str(demos), "--data", str(work / "data"), *sets],
                            stdout=subprocess.PIPE, text=True)
    try:
        line = ""
        while not line.startswith("hysteroguide trainer: "):
            line = proc.stdout.readline()
            if not line and proc.poll() is not None:
                raise SystemExit("the server did not start")
        url = line.split(": ", 1)[1].strip()
        t0 = time.monotonic()
        tally = asyncio.run(drive(url, args.clients, args.seconds, proc.pid))
        wall = time.monotonic() - t0
        alive = proc.poll() is None
        with urllib.request.urlopen(url.split("/?")[0] + "/healthz", timeout=10) as r:
            healthy = r.status == 200
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    rss = tally.pop("rss_mb")
    warm = [m for t, m in rss if t >= min(10.0, args.seconds / 3)]
    result = {"machine": platform.platform(), "cores": os.cpu_count(), "clients": args.clients,
              "seconds": args.seconds, "wall_s": wall, "server_alive": alive, "healthz_after": healthy,
              "rss_mb_after_warmup": warm[0] if warm else None, "rss_mb_end": rss[-1][1] if rss else None,
              "rss_mb_max": max(m for _, m in rss) if rss else None, **tally}
    table = Table(title=f"trainer under load: {args.clients} clients x {args.seconds:g} s")
    table.add_column("figure")
    table.add_column("value")
    for k, v in result.items():
        if k not in ("machine", "errors"):
            table.add_row(k, f"{v:.1f}" if isinstance(v, float) else str(v))
    Console().print(table)
    if args.json:
        write_json(args.json, {**result, "rss_series": rss})


if __name__ == "__main__":
    main()
