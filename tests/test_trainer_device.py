"""The web trainer driven by a haptic device through the bridge's protocol (``hysteroguide trainer
--device-port``): a simulated device in its own process on 127.0.0.1 drives a trial over the websocket (small
anatomy, scripted agent), gets the force back from the bridge's 1 kHz loop; the keyboard when no device is
connected; bad datagrams; loopback only."""

from __future__ import annotations

import json
import multiprocessing as mp
import socket
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402
from typer.testing import CliRunner  # noqa: E402

from hysteroguide.app import Resources, TrainerConfig, create_app  # noqa: E402
from hysteroguide.app.device import TrainerDevice, device_action  # noqa: E402
from hysteroguide.devices import BridgeConfig, BridgeError  # noqa: E402
from hysteroguide.devices.protocol import (  # noqa: E402
    FLAG_CLAMPED,
    FLAG_CONTACT,
    FLAG_STALE_PHYSICS,
    FLAG_STALE_POSE,
)
from hysteroguide.envs.config import EnvConfig  # noqa: E402
from hysteroguide.physics import ScopePose  # noqa: E402
from trainer_client import run_trial  # noqa: E402

TOKEN = "device-token-0123456789"
BASE = "http://127.0.0.1:8000"
WS_HEADERS = {"origin": BASE, "host": "127.0.0.1:8000"}
MAX_FORCE_N = 6.0
TRIAL_S = 6.0  # simulated; the device sends for DEVICE_S of wall-clock time from the start
DEVICE_S = 3.0
HOLD_S = 0.5  # the hand holds still this long, then advances at SPEED
SPEED_M_S = 0.01


@pytest.fixture(scope="module")
def device(small_anatomy):
    dev = TrainerDevice(small_anatomy, port=0, config=BridgeConfig(max_force_n=MAX_FORCE_N)).start()
    yield dev
    dev.close()


@pytest.fixture(scope="module")
def resources(small_anatomy, small_demos, device, tmp_path_factory):
    from hysteroguide.envs.scripted import CentrelinePolicy
    from hysteroguide.instructor import ExpertCohort

    config = TrainerConfig(data_dir=tmp_path_factory.mktemp("trainer-device-data"), token=TOKEN, port=8000,
                           max_messages_per_s=400.0, burst_messages=200)
    return Resources(anatomy=small_anatomy, policy=CentrelinePolicy(small_anatomy),
                     cohort=ExpertCohort.from_demos(small_demos[0]), config=config,
                     env_config=EnvConfig(max_episode_time_s=TRIAL_S), device=device)


@pytest.fixture(scope="module")
def client(resources):
    return TestClient(create_app(resources), base_url=BASE)


def _ws(client):
    return client.websocket_connect(f"/ws?token={TOKEN}", headers=WS_HEADERS)


def _wait_disconnected(device, timeout_s=5.0):
    t0 = time.monotonic()
    while device.status()["connected"] and time.monotonic() - t0 < timeout_s:
        time.sleep(0.05)
    assert not device.status()["connected"]


# --- the device's action ----------------------------------------------------------------------------------------
def test_device_pose_becomes_bounded_increments_of_the_env_command(small_params):
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv, axis_from_angles

    env = CervicalPassageEnv(small_params)
    env.reset(seed=0)
    tip, pitch, yaw = env.unwrapped.commanded_pose
    axis = axis_from_angles(pitch, yaw)
    step_m = env.config.max_translation_mm_s * 1e-3 * env.dt  # 1 mm per control step
    a = device_action(env, ScopePose.make(tip + [0.3 * step_m, -0.2 * step_m, 0.0], axis))
    np.testing.assert_allclose(a, [0.3, -0.2, 0.0, 0.0, 0.0], atol=1e-6)  # inside the limit: exactly there
    a = device_action(env, ScopePose.make(tip + [0.05, 0.05, 0.0], axis))  # 70 mm away: full speed towards it
    np.testing.assert_allclose(a[:3], [2 ** -0.5, 2 ** -0.5, 0.0], atol=1e-6)
    turned = axis_from_angles(pitch + 0.2, yaw - 0.2)
    a = device_action(env, ScopePose.make(tip, turned))
    assert a[3] == 1.0 and a[4] == -1.0  # 0.2 rad is beyond 0.5 deg per step: clipped at the limit
    env.step(device_action(env, ScopePose.make(tip + [0.0005, 0.0, 0.0], axis)))
    # the env went there
    np.testing.assert_allclose(env.unwrapped.commanded_pose[0], tip + [0.0005, 0.0, 0.0], atol=1e-12)
    env.close()


def test_a_port_in_use_is_a_bridge_error(small_anatomy):
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        with pytest.raises(BridgeError, match="cannot listen on 127.0.0.1"):
            TrainerDevice(small_anatomy, port=taken.getsockname()[1]).start()


@pytest.mark.parametrize("args, message", [(["--device-port", "70000"], "--device-port 70000"),
                                           (["--device-max-force-n", "-1"], "--device-max-force-n"),
                                           (["--device-realtime"], "--device-realtime: needs --device-port")])
def test_trainer_cli_bad_device_options_exit_2(args, message, tmp_path):
    from hysteroguide.cli import app

    res = CliRunner().invoke(app, ["trainer", "--data", str(tmp_path / "d"), *args])
    assert res.exit_code == 2 and message in " ".join(res.output.split())
    assert not (tmp_path / "d").exists()


def test_the_force_loop_process_asks_for_the_real_time_scheduler(small_anatomy):
    import os

    plain = TrainerDevice(small_anatomy, port=0).start()
    rt = TrainerDevice(small_anatomy, port=0, realtime=True).start()
    try:
        assert plain.endpoint.realtime_refused is None
        assert os.sched_getscheduler(plain.endpoint._proc.pid) == os.SCHED_OTHER
        policy = os.sched_getscheduler(rt.endpoint._proc.pid)
        refused = rt.endpoint.realtime_refused
        # granted (root or an rtprio limit): FIFO; refused: an ordinary process, and the reason is said
        assert (refused is None and policy == os.SCHED_FIFO) or (
            isinstance(refused, str) and "real-time scheduling refused" in refused and policy == os.SCHED_OTHER)
        assert os.sched_getscheduler(0) == os.SCHED_OTHER  # this process (the physics) stays an ordinary one
    finally:
        rt.close()
        plain.close()


def test_a_new_trial_ramps_the_force_again(small_anatomy):
    from hysteroguide.devices import DeviceMapping, ForceLoop, Snapshot
    from hysteroguide.devices.protocol import FLAG_ENGAGING, encode_pose

    loop = ForceLoop(DeviceMapping.for_anatomy(small_anatomy), config=BridgeConfig(engage_s=0.5))
    for k in range(1200):  # the hand, still, every 1 ms from t = 1 s
        loop.on_datagram(encode_pose(k, 1.0 + k * 1e-3, (0.0, 0.0, 0.0), (1, 0, 0, 0)), ("127.0.0.1", 40000),
                         1.0 + k * 1e-3)
    cmd = loop.command(2.0)
    tool = cmd.tip_position - loop.scope.radius_m * cmd.axis + loop.mapping.frame[:, 0] * 1e-3

    def force(t, scene):
        snap = Snapshot(1, t, 1.0, tool, np.zeros(3), cmd.axis, np.zeros(3), 1, False, False, 0.0, scene)
        return loop.force(t, snap)

    f0, flags0 = force(1.6, 1)  # the first trial's first snapshot: the ramp (re)starts
    f1, flags1 = force(2.15, 1)
    f2, flags2 = force(2.16, 2)  # the next trial: a new scene under the same hand
    f3, _ = force(2.185, 2)
    assert not f0.any() and flags0 & FLAG_ENGAGING and not flags1 & FLAG_ENGAGING
    assert f1[0] == pytest.approx(2.0) and not f2.any() and flags2 & FLAG_ENGAGING  # 2000 N/m x 1 mm
    assert f3[0] == pytest.approx(0.05 * f1[0]) and loop.counters.scenes == 2


# --- loopback only ----------------------------------------------------------------------------------------------
def test_the_device_endpoint_listens_on_loopback_only(device):
    assert device.endpoint.host == "127.0.0.1" and device.port > 0
    udp = Path("/proc/net/udp")
    if not udp.exists():
        pytest.skip("no /proc/net/udp on this system")
    rows = [line.split() for line in udp.read_text().splitlines()[1:]]
    local = [r[1] for r in rows if int(r[1].split(":")[1], 16) == device.port]
    assert local and all(addr.split(":")[0] == "0100007F" for addr in local), local  # 127.0.0.1, nothing else
    tcp6 = Path("/proc/net/udp6")
    if tcp6.exists():
        assert not [r for r in (line.split() for line in tcp6.read_text().splitlines()[1:])
                    if int(r[1].split(":")[1], 16) == device.port]


# --- the keyboard when no device is connected -------------------------------------------------------------------
def test_without_a_device_the_keyboard_drives_as_before(client, device):
    _wait_disconnected(device)
    with _ws(client) as ws:
        welcome = json.loads(ws.receive_text())
        assert welcome["type"] == "welcome" and welcome["device"]["port"] == device.port
        assert not welcome["device"]["connected"]
        frames, texts = run_trial(ws, "keys", axes=(1.0, 0.0, 0.0, 0.0, 0.0), timeout_s=180.0)
    end = texts[-1]  # 30 mm/s for 6 s runs into the tissue: any outcome but an error
    assert end["type"] == "trial_end" and end["outcome"] != "error" and end["assessment"], end.get("error")
    headers = [f[0] for f in frames]
    assert all(h["input"] == "keyboard" for h in headers)
    assert all(not h["device"]["connected"] and not h["device"]["driving"] for h in headers)
    assert headers[-1]["tip"][0] > headers[0]["tip"][0] + 5e-3  # 'advance' moved the scope along +x
    stats = client.get(f"/api/stats?token={TOKEN}").json()
    assert stats["device"]["port"] == device.port and stats["device"]["alive"]


# --- a device drives a trial ------------------------------------------------------------------------------------
def _device_main(mapping, poses, address, duration_s, ready, results) -> None:
    from hysteroguide.devices.simulated import SimulatedDevice

    dev = SimulatedDevice(mapping, motion=None, hand_stiffness_n_m=None)  # a rigid replay: the force as rendered
    ready.put(time.monotonic())
    results.put(dev.run(address, duration_s + 0.5, stop_sending_after_s=duration_s, poses=poses))


def test_a_device_drives_the_trial_and_feels_the_force(client, resources, device, small_anatomy):
    from hysteroguide.physics import ScriptedInsertion

    _wait_disconnected(device)
    start = ScriptedInsertion(small_anatomy)
    advance = start.initial_pose().axis

    def motion(t):  # hold, then advance along the scripted insertion's start axis (into the canal)
        p = start.initial_pose()
        return ScopePose.make(p.tip_position + advance * SPEED_M_S * max(0.0, t - HOLD_S), p.axis)

    from hysteroguide.devices.simulated import SimulatedDevice

    poses = SimulatedDevice(device.mapping, motion).sample(DEVICE_S + 0.5)
    ctx = mp.get_context("spawn")
    ready, results = ctx.Queue(), ctx.Queue()
    proc = ctx.Process(target=_device_main, args=(device.mapping, poses, device.endpoint.address, DEVICE_S, ready,
                                                  results), daemon=True)
    proc.start()
    try:
        t_device = ready.get(timeout=120)
        with _ws(client) as ws:
            ws.receive_text()
            garbage = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # from another port, mid-trial
            time.sleep(0.8)
            rng = np.random.default_rng(0)
            for n in range(100):
                garbage.sendto(rng.bytes(int(rng.integers(0, 200))) if n else b"\0" * 3000, device.endpoint.address)
            garbage.close()
            # the page's keys say "withdraw" throughout: the device must win while it is fresh
            frames, texts = run_trial(ws, "hand", axes=(-1.0, 0.0, 0.0, 0.0, 0.0), timeout_s=180.0)
            stats = client.get(f"/api/stats?token={TOKEN}").json()
        rec = results.get(timeout=60)
    finally:
        proc.join(timeout=20)
        if proc.is_alive():
            proc.terminate()
    assert texts[-1]["type"] == "trial_end" and texts[-1]["outcome"] in ("time_limit", "success"), texts[-1]
    headers = [f[0] for f in frames]
    driven = [i for i, h in enumerate(headers) if h["input"] == "device"]
    assert len(driven) > 10, [h["input"] for h in headers]
    assert all(headers[i]["device"]["driving"] and headers[i]["device"]["connected"] for i in driven)
    assert sum(headers[i]["device"]["fresh"] for i in driven) >= 0.8 * len(driven)  # (said just after the step)
    # the scope advanced with the hand, against the keys
    approach = np.asarray(small_anatomy.geometry.approach_direction)
    depth = np.array([np.asarray(h["tip"]) @ approach for h in headers])
    hand_depth = []
    for i in driven:
        k = min(int((frames[i][2] - t_device) * 1000), len(poses) - 1)
        hand_depth.append(np.asarray(device.mapping.to_world(*poses[k]).tip_position) @ approach)
    gain = depth[driven[-1]] - depth[driven[0]]
    hand_gain = hand_depth[-1] - hand_depth[0]
    assert gain > 5e-3 and gain > 0.3 * hand_gain, (gain, hand_gain)
    assert abs(depth[driven[-1]] - hand_depth[-1]) < 0.015  # within the coupling's lag and the hand's give
    # once the device stopped (stale after 50 ms), the keyboard drives again: withdraw
    after = [i for i in range(driven[-1] + 1, len(headers)) if headers[i]["input"] == "keyboard"]
    assert len(after) > 5 and depth[after[-1]] < depth[after[0]] - 2e-3
    assert not headers[after[-1]]["device"]["fresh"]
    # the force loop: 1 kHz-ish, increasing sequence numbers, non-zero force in contact, clamped
    st = rec.stats()
    sending = rec.received_s <= rec.sent_s[-1]  # pose -> force latency while the hand sends (the echo then is fresh)
    latency_ms = 1e3 * (rec.received_s[sending] - rec.echo_s[sending])
    st["latency_p95_ms"] = float(np.percentile(latency_ms, 95))
    assert np.all(np.diff(rec.seq) > 0) and st["dropped"] == 0
    assert st["rate_hz"] > 400, st  # 1000 Hz on an idle machine; 600-930 here, shared with other work
    mags = np.linalg.norm(rec.force_n, axis=1)
    live = (rec.flags & (FLAG_STALE_POSE | FLAG_STALE_PHYSICS)) == 0
    contact = live & ((rec.flags & FLAG_CONTACT) != 0)
    assert contact.sum() > 50 and mags[contact].max() > 0.2, (contact.sum(), mags.max())
    assert np.isfinite(mags).all() and mags.max() <= MAX_FORCE_N + 1e-9
    assert max(h["force_n"] for h in headers) > 0.1  # the page's gauge showed it too
    # the 100 bad datagrams (one of 3000 bytes) were counted and dropped; the server and the loop lived on
    status = device.status()
    assert status["malformed"] >= 100 and status["alive"]
    assert client.get("/healthz").status_code == 200
    session = [s for s in stats["sessions"] if s["device_steps"]]
    assert len(session) == 1 and session[0]["device_steps"] >= len(driven) - 1  # (the send window drops frames)
    assert stats["device"]["malformed"] >= 100
    print(f"\ndevice: {st['poses_sent']} poses sent, {status['accepted']} accepted; {st['forces_received']} "
          f"forces at {st['rate_hz']:.0f}/s, p99 jitter "
          f"{st['jitter_p99_ms']:.2f} ms, pose->force p95 {st['latency_p95_ms']:.2f} ms, "
          f"peak {st['peak_force_N']:.2f} N, clamped {np.mean((rec.flags[live] & FLAG_CLAMPED) != 0):.0%} of live "
          f"packets (median force {np.round(np.median(rec.force_n[live], axis=0), 2).tolist()} N, device frame; "
          f"tissue force on the scope, page: max {max(h['force_n'] for h in headers):.2f} N); "
          f"trial at {headers[driven[-1]]['rt']:.2f}x real time: {len(driven)} "
          f"device frames, scope +{gain * 1e3:.1f} mm for hand +{hand_gain * 1e3:.1f} mm; session {session[0]}")
