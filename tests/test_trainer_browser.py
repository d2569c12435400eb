"""The web trainer in a real browser: Debian's Chromium driven by Playwright (``executable_path``; never
``playwright install``). The server runs on 127.0.0.1 on a free port, on the small anatomy with the scripted
agent. Set ``HYSTEROGUIDE_SCREENSHOTS=DIR`` to keep the screenshots (the README's come from here)."""

from __future__ import annotations

import io
import os
import shutil
import threading
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("fastapi")
playwright = pytest.importorskip("playwright.sync_api", reason="pip install playwright (the test extra)")
CHROMIUM = shutil.which("chromium") or ("/usr/bin/chromium" if os.path.exists("/usr/bin/chromium") else None)
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed ('make test' installs "
                                                         "it with apt when run as root)")
ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
        "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
        "--disable-quic", "--autoplay-policy=no-user-gesture-required"]
TOKEN = "browser-token-0123456789"


@pytest.fixture(scope="module")
def server(small_anatomy, small_demos, tmp_path_factory):
    from hysteroguide.app import Resources, TrainerConfig, create_app
    from hysteroguide.app.serve import _Server
    from hysteroguide.envs.config import EnvConfig
    from hysteroguide.envs.scripted import CentrelinePolicy
    from hysteroguide.instructor import ExpertCohort

    config = TrainerConfig(data_dir=tmp_path_factory.mktemp("browser-data"), token=TOKEN, port=0)
    res = Resources(anatomy=small_anatomy, policy=CentrelinePolicy(small_anatomy),
                    cohort=ExpertCohort.from_demos(small_demos[0]), config=config,
                    env_config=EnvConfig(max_episode_time_s=6.0))  # 3 s raced the keys test on a slow machine:
    # its trial hit the limit during the screenshots (the scope frozen, the view covered; fresh-clone CI)
    app = create_app(res)
    urls: list[str] = []
    srv = _Server(app, config, urls.append)
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    t0 = time.monotonic()
    while not urls and time.monotonic() - t0 < 30:
        time.sleep(0.05)
    assert urls and urls[0].startswith("http://127.0.0.1:"), "the server did not start"
    yield app, urls[0]
    srv.server.should_exit = True
    thread.join(timeout=10)


@pytest.fixture(scope="module")
def browser():
    with playwright.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


@pytest.fixture()
def page(browser):
    ctx = browser.new_context(viewport={"width": 1280, "height": 720}, bypass_csp=True)  # CSP bars the test's eval
    pg = ctx.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    yield pg
    ctx.close()
    assert not errors, errors


def _shot(pg, name: str, selector: str | None = None) -> np.ndarray:
    import matplotlib.image as mpimg

    png = (pg.locator(selector) if selector else pg).screenshot()
    keep = os.environ.get("HYSTEROGUIDE_SCREENSHOTS")
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        Path(keep, f"{name}.png").write_bytes(png)
    return mpimg.imread(io.BytesIO(png), format="png")[:, :, :3]


def _start(pg, url: str, extra: str = "") -> None:
    pg.goto(url + extra)
    pg.wait_for_function("window.__hg && window.__hg.state === 'ready'", timeout=60_000)
    pg.click("#btn-go")
    pg.wait_for_function("window.__hg.state === 'running' && window.__hg.framesDrawn > 2", timeout=60_000)


def _server_tip(app) -> np.ndarray:
    sessions = [s for s in app.state.sessions if s.loop is not None and s.loop.trial is not None]
    assert len(sessions) == 1
    return sessions[0].loop.trial.env.sim.scope_pose().tip_position.copy()


def test_keys_move_the_scope_on_the_server_and_the_view_is_drawn(server, page):
    app, url = server
    _start(page, url)
    first = _shot(page, "trainer-endoscope-start", "#view").mean(axis=2)
    before = _server_tip(app)
    page.keyboard.down("KeyW")
    # hold the key until the server's scope has moved (or 30 s) rather than a fixed 1 s
    t0 = time.monotonic()
    while time.monotonic() - t0 < 30.0 and _server_tip(app)[0] - before[0] <= 3e-3:
        time.sleep(0.1)
    page.keyboard.up("KeyW")
    after = _server_tip(app)
    assert after[0] - before[0] > 3e-3, (before, after)  # advanced along the approach (x) by millimetres
    page.wait_for_function("window.__hg.framesDrawn > 8")
    # the page draws asynchronously (a render worker, dropped frames, a lowered resolution on a slow machine): look
    # again for up to 5 s until the view shows the scope's new place (seen 2026-12-18 and 2026-12-21: a first
    # look nearly uniform and dark, the same as before the keys)
    t0 = time.monotonic()
    while True:
        grey = _shot(page, "trainer-endoscope", "#view").mean(axis=2)
        if (np.abs(grey - first) > 0.02).mean() > 0.1 or time.monotonic() - t0 > 5.0:
            break
        time.sleep(0.25)
    seen = (f"tip {before} -> {after} m; view std {grey.std():.3f}, mean {grey.mean():.3f}, "
            f"share off the corner {(np.abs(grey - grey[0, 0]) > 0.02).mean():.3f}, "
            f"share changed since the start {(np.abs(grey - first) > 0.02).mean():.3f}")
    assert grey.std() > 0.05, seen  # a lit, shaded lumen, not a blank canvas
    # the view follows the scope: a good part of it changed as the tip advanced millimetres (once, 2026-12-18,
    # "most pixels differ from the corner pixel" failed without being reproduced; this asks what is meant)
    assert (np.abs(grey - first) > 0.02).mean() > 0.1, seen
    stats = app.state.sessions and next(iter(app.state.sessions)).stats.to_dict()
    assert stats["input_latency_ms"]["n"] > 0


HIGH_FORCE = ("window.__hg.state === 'running' && window.__hg.lastHeader && window.__hg.lastHeader.force_n > 1.0 "
              "&& window.__hg.lastHeader.guidance.zone !== 'green'")


def test_force_gauge_and_a_cue_in_a_high_force_state(server, page):
    _, url = server
    seen = []
    for _ in range(3):  # a new trial if one ends first (a fresh-clone run beside other work, 2026-12-24: the
        # starved page's keys reached the server too late, so the scope held still until the time limit)
        _start(page, url, "&view=research")
        page.keyboard.down("KeyW")
        page.keyboard.down("KeyR")  # advance while lifting the tip into the anterior wall
        page.wait_for_function(f"({HIGH_FORCE}) || window.__hg.state === 'ended'", timeout=60_000)
        if page.evaluate(HIGH_FORCE):
            break
        page.keyboard.up("KeyR")
        page.keyboard.up("KeyW")
        seen.append(page.evaluate("JSON.stringify({s: window.__hg.state, h: window.__hg.lastHeader && "
                                  "[window.__hg.lastHeader.t, window.__hg.lastHeader.force_n, "
                                  "window.__hg.lastHeader.guidance.zone], e: window.__hg.lastTrialEnd && "
                                  "window.__hg.lastTrialEnd.outcome})"))
    else:
        raise AssertionError(f"no trial reached amber above 1 N: {seen}")
    page.keyboard.up("KeyR")
    page.keyboard.up("KeyW")
    zone = page.get_attribute("#gauge", "data-zone")
    assert zone in ("amber", "red", "stop")
    assert page.is_visible("#gauge")
    h = page.evaluate("window.__hg.lastHeader")
    assert "ghost" in h  # research view: the agent's ghost rides along
    page.wait_for_function("!document.getElementById('message').classList.contains('hidden') || "
                           "!document.getElementById('arrow').classList.contains('hidden')", timeout=30_000)
    _shot(page, "trainer-high-force")


def test_a_scripted_trial_ends_with_its_assessment(server, page):
    _, url = server
    _start(page, url)
    page.keyboard.down("KeyW")
    try:
        page.wait_for_function("window.__hg.state === 'ended'", timeout=90_000)
    except Exception:
        raise AssertionError(page.evaluate("JSON.stringify({s: window.__hg.state, m: window.__hg.messages, "
                                           "h: window.__hg.lastHeader && window.__hg.lastHeader.t, "
                                           "st: document.getElementById('status').textContent})")) from None
    page.keyboard.up("KeyW")
    assert page.is_visible("#end-screen")
    rows = page.locator("#end-screen table.metrics tr").count()
    assert rows >= 8  # header + the seven assessed metrics
    # holding "advance" for the 3 s trial ends it at the time limit or, on the rate-stiffened viscoelastic tissue,
    # at the unsafe-force stop or a false passage (a fresh-clone run, 2026-12-21): whichever, the end screen names
    # the outcome the server ended the trial with
    title = page.inner_text("#end-title")
    end = page.evaluate("({o: window.__hg.lastTrialEnd.outcome, t: window.__hg.lastTrialEnd.trial})")
    assert end["o"] in ("time_limit", "unsafe_force", "false_passage", "perforation"), end
    assert title == f"Trial {end['t']}: {end['o'].replace('_', ' ')}", (title, end)
    _shot(page, "trainer-assessment")


def test_the_page_without_the_token_is_refused(server, browser):
    _, url = server
    ctx = browser.new_context()
    pg = ctx.new_page()
    resp = pg.goto(url.split("?")[0])
    assert resp.status == 401
    ctx.close()


@pytest.fixture(scope="module")
def device_server(small_anatomy, small_demos, tmp_path_factory):
    """The trainer with a haptic device endpoint (``--device-port``) on a free 127.0.0.1 port."""
    from hysteroguide.app import Resources, TrainerConfig, create_app
    from hysteroguide.app.device import TrainerDevice
    from hysteroguide.app.serve import _Server
    from hysteroguide.envs.config import EnvConfig
    from hysteroguide.envs.scripted import CentrelinePolicy
    from hysteroguide.instructor import ExpertCohort

    device = TrainerDevice(small_anatomy, port=0).start()
    config = TrainerConfig(data_dir=tmp_path_factory.mktemp("browser-device-data"), token=TOKEN, port=0)
    res = Resources(anatomy=small_anatomy, policy=CentrelinePolicy(small_anatomy),
                    cohort=ExpertCohort.from_demos(small_demos[0]), config=config,
                    env_config=EnvConfig(max_episode_time_s=20.0), device=device)
    urls: list[str] = []
    srv = _Server(create_app(res), config, urls.append)
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    t0 = time.monotonic()
    while not urls and time.monotonic() - t0 < 30:
        time.sleep(0.05)
    assert urls, "the server did not start"
    yield device, urls[0]
    srv.server.should_exit = True
    thread.join(timeout=10)
    device.close()


def test_the_bar_shows_the_haptic_device(device_server, page):
    import socket

    from hysteroguide.devices.protocol import encode_pose

    device, url = device_server
    page.goto(url)
    page.wait_for_function("window.__hg && window.__hg.state === 'ready'", timeout=60_000)
    assert page.is_visible("#device") and page.get_attribute("#device", "data-state") == "waiting"
    assert str(device.port) in page.inner_text("#device")
    stop = threading.Event()

    def hand() -> None:  # a still hand at home, 500 poses/s
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            seq = 0
            while not stop.is_set():
                s.sendto(encode_pose(seq, time.monotonic(), (0.0, 0.0, 0.0), (1, 0, 0, 0)), device.endpoint.address)
                seq += 1
                time.sleep(0.002)

    sender = threading.Thread(target=hand, daemon=True)
    sender.start()
    try:
        page.click("#btn-go")
        # the bar, its text and the frame's input read in the same task as the "driving" state they belong to (read
        # one after the other, a later frame once said "stale" in between: fresh-clone run, 2026-12-21)
        seen = page.wait_for_function(
            "(() => { const d = window.__hg.device; if (!d || !d.driving) return false;"
            " const el = document.getElementById('device');"
            " return {state: el.getAttribute('data-state'), text: el.innerText,"
            " input: window.__hg.lastHeader.input}; })()", timeout=60_000).json_value()
        assert seen["state"] == "driving"
        assert "driving" in seen["text"]
        assert seen["input"] == "device"
    finally:
        stop.set()
        sender.join(timeout=5)
    page.wait_for_function("window.__hg.device && !window.__hg.device.fresh", timeout=30_000)  # stale: keys drive
    assert page.get_attribute("#device", "data-state") in ("stale", "waiting")
