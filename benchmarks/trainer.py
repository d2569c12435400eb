"""Web trainer benchmark in a real browser: key -> server latency, the server's stream and real time, the page's
frame rate and cost per frame.

    python benchmarks/trainer.py [--small] [--seconds 20] [--json FILE]

Debian's Chromium (headless, software GL: SwiftShader) drives the page through Playwright while a scripted key
sequence (advance, steer, pause) runs for ``--seconds`` of wall time, at 1280x720 and at 320x180. Reported:
- **key -> server**: the page's key-event time stamp to the websocket message's arrival in the server (same
  machine, same clock), p50 / p95;
- **stream**: frames the physics made and the server sent per second (the env's 30 Hz control rate is the
  display rate), frames dropped by the send window;
- **real time**: simulated seconds per wall second of the trial (1.0 = the 150 physics steps per simulated second
  are held), the overruns (steps more than 3 frames late), and the server's cost per frame: the env step (5
  physics steps) with the instructor's guidance, and the surface mapping with the frame's encoding;
- **page**: frames drawn per second and the page's cost per drawn frame (vertex upload + both views' render
  calls + HUD, in JS; with SwiftShader most of the GL work happens inside the render call, so on a GPU the cost
  is that minus the rasterisation).
The default is the default anatomy (29 k visual faces) with the cached agent and cohort (or, until they are cached,
a scripted agent and stand-in cohort: the costs measured here do not depend on them); ``--small`` uses the small
test anatomy. Run it alone: the machine's other load changes every figure.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
sys.path.insert(0, str(Path(__file__).parent))

import numpy as np  # noqa: E402

from _trainer_common import resources, serve_in_thread  # noqa: E402
from hysteroguide._io import write_json  # noqa: E402
from hysteroguide.app import TrainerConfig  # noqa: E402

ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
        "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
        "--disable-quic"]
# (key, seconds held): into the first millimetres of the canal, then back and forth there with small steering
# moves (net motion ~0, light contact: the cost of a person exploring the os, not of a ram into a wall, which
# slows any step with many contact rows, issue 16)
SCRIPT = [("KeyW", 0.3), (None, 0.3), ("KeyW", 0.2), ("KeyS", 0.2), ("KeyD", 0.2), ("KeyA", 0.2), (None, 0.3),
          ("ArrowUp", 0.2), ("ArrowDown", 0.2), ("KeyW", 0.2), ("KeyS", 0.4)]


def run_viewport(browser, app, url: str, size: tuple[int, int], seconds: float) -> dict:
    ctx = browser.new_context(viewport={"width": size[0], "height": size[1]}, bypass_csp=True)
    pg = ctx.new_page()
    pg.goto(url)
    pg.wait_for_function("window.__hg && window.__hg.state === 'ready'", timeout=120_000)
    pg.click("#btn-go")
    pg.wait_for_function("window.__hg.state === 'running' && window.__hg.framesDrawn > 2", timeout=120_000)
    session = next(s for s in app.state.sessions if s.loop is not None)
    s0 = session.stats.to_dict()
    drawn0 = pg.evaluate("window.__hg.framesDrawn")
    for series in (session.stats.latency_ms, session.stats.step_ms, session.stats.frame_ms):
        series.clear()
    t0 = time.monotonic()
    k = 0
    while time.monotonic() - t0 < seconds and session.loop is not None:
        key, hold = SCRIPT[k % len(SCRIPT)]
        k += 1
        if key:
            pg.keyboard.down(key)
        time.sleep(hold)
        if key:
            pg.keyboard.up(key)
    wall = time.monotonic() - t0
    s1 = session.stats.to_dict()
    page = pg.evaluate("({drawn: window.__hg.framesDrawn, ms: window.__hg.drawMs, h: window.__hg.lastHeader})")
    loop = session.loop
    rt = loop.sim_time / loop.wall_time if loop is not None and loop.wall_time > 0 else page["h"].get("rt")
    ms = np.asarray(page["ms"], dtype=float)
    ctx.close()
    return {
        "viewport": f"{size[0]}x{size[1]}", "wall_s": round(wall, 2),
        "key_to_server_ms": s1["input_latency_ms"],
        "frames_made_per_s": (s1["frames_made"] - s0["frames_made"]) / wall,
        "frames_sent_per_s": (s1["frames_sent"] - s0["frames_sent"]) / wall,
        "frames_dropped": s1["frames_dropped"] - s0["frames_dropped"],
        "real_time_factor": rt, "overruns": s1["overruns"] - s0["overruns"],
        "page_frames_per_s": (page["drawn"] - drawn0) / wall,
        "page_ms_per_frame": {"p50": float(np.percentile(ms, 50)), "p95": float(np.percentile(ms, 95))},
        "server_step_ms": s1["server_step_ms"], "server_frame_ms": s1["server_frame_ms"],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--small", action="store_true", help="the small test anatomy and a scripted agent")
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright
    from rich.console import Console
    from rich.table import Table

    chromium = shutil.which("chromium")
    if chromium is None:
        raise SystemExit("Debian's chromium is needed: apt-get install chromium")
    work = Path(tempfile.mkdtemp(prefix="hg-trainer-bench-"))
    config = TrainerConfig(data_dir=work / "data", port=0, max_active_trials=1)
    res, what = resources(config, small=args.small, work=work)
    res = type(res)(**{**res.__dict__, "pool": None,
                       "env_config": res.env_config.__class__(max_episode_time_s=max(120.0, 2 * args.seconds))})
    app, url, stop = serve_in_thread(res)
    rows = []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=ARGS)
            for size in ((1280, 720), (320, 180)):
                rows.append(run_viewport(browser, app, url, size, args.seconds))
            browser.close()
    finally:
        stop()
        shutil.rmtree(work, ignore_errors=True)
    table = Table(title=f"web trainer ({what}, {res.anatomy.n_visual_faces} visual faces), {platform.machine()}, "
                        f"{os.cpu_count()} cores")
    for col in ("viewport", "key->server p50/p95 ms", "made/s", "sent/s", "dropped", "real time", "overruns",
                "server step / frame ms p50", "page frames/s", "page ms/frame p50/p95"):
        table.add_column(col)
    for r in rows:
        lat = r["key_to_server_ms"]
        table.add_row(r["viewport"], f"{lat['p50']:.1f} / {lat['p95']:.1f}" if lat["n"] else "-",
                      f"{r['frames_made_per_s']:.1f}", f"{r['frames_sent_per_s']:.1f}", str(r["frames_dropped"]),
                      f"{r['real_time_factor']:.2f}", str(r["overruns"]),
                      f"{r['server_step_ms']['p50']:.1f} / {r['server_frame_ms']['p50']:.1f}",
                      f"{r['page_frames_per_s']:.1f}",
                      f"{r['page_ms_per_frame']['p50']:.1f} / {r['page_ms_per_frame']['p95']:.1f}")
    Console().print(table)
    if args.json:
        write_json(args.json, {"machine": platform.platform(), "cores": os.cpu_count(), "resources": what,
                               "visual_faces": res.anatomy.n_visual_faces,
                               "seconds": args.seconds, "rows": rows})


if __name__ == "__main__":
    main()
