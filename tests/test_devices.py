"""The haptic bridge: wire format, device frame, the force loop's rules (virtual coupling, safety, robustness),
and one end-to-end run of a simulated device against a real bridge on 127.0.0.1."""

from __future__ import annotations

import math
import socket
import struct
import threading

import numpy as np
import pytest
from typer.testing import CliRunner

from hysteroguide.devices import BridgeConfig, BridgeError, DeviceMapping, ForceLoop, HapticBridge, Snapshot
from hysteroguide.devices.mapping import axis_from_quaternion, quaternion_from_axis
from hysteroguide.devices.protocol import (
    FLAG_CLAMPED,
    FLAG_CONTACT,
    FLAG_ENGAGING,
    FLAG_STALE_PHYSICS,
    FLAG_STALE_POSE,
    FLAG_UNSTABLE,
    FORCE_SIZE,
    POSE_SIZE,
    ProtocolError,
    decode_force,
    decode_pose,
    encode_force,
    encode_pose,
    seq_newer,
)
from hysteroguide.devices.simulated import SimulatedDevice, scripted_motion
from hysteroguide.physics import ScopeParams, ScopePose

K = ScopeParams().coupling_stiffness_n_m
R = ScopeParams().radius_m
CLIENT = ("127.0.0.1", 40000)


# --- wire format --------------------------------------------------------------------------------------------
def test_packets_round_trip_with_documented_sizes():
    assert (POSE_SIZE, FORCE_SIZE) == (76, 56)
    p = decode_pose(encode_pose(7, 1.25, (0.01, -0.002, 0.003), (1.0, 0.0, 0.0, 0.0)))
    assert p.seq == 7 and p.t_device_s == 1.25 and p.position_m == (0.01, -0.002, 0.003)
    assert p.quaternion == (1.0, 0.0, 0.0, 0.0)
    f = decode_force(encode_force(2**32 + 3, FLAG_CONTACT, 7, 1.25, (0.5, -1.0, 2.0), 3.5))
    assert f == (3, FLAG_CONTACT, 7, 1.25, (0.5, -1.0, 2.0), 3.5)  # sequence numbers wrap at 2**32


@pytest.mark.parametrize("mutate, why", [
    (lambda b: b[:-1], "bytes"),
    (lambda b: b + b"\0", "bytes"),
    (lambda b: b"XXXX" + b[4:], "magic"),
    (lambda b: b[:4] + bytes([9]) + b[5:], "version"),
    (lambda b: b[:5] + bytes([2]) + b[6:], "kind"),
    (lambda b: b[:20] + struct.pack("<d", math.nan) + b[28:], "non-finite"),
    (lambda b: b[:44] + struct.pack("<4d", 0.0, 0.0, 0.0, 0.0), "quaternion"),
])
def test_malformed_pose_is_a_protocol_error_saying_why(mutate, why):
    good = encode_pose(1, 0.0, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))
    with pytest.raises(ProtocolError, match=why):
        decode_pose(mutate(good))


def test_sequence_numbers_compare_across_the_wrap():
    assert seq_newer(1, 0) and not seq_newer(0, 1) and not seq_newer(5, 5)
    assert seq_newer(0, 2**32 - 1) and seq_newer(3, 2**32 - 2)
    assert not seq_newer(2**32 - 1, 0)


# --- device frame -------------------------------------------------------------------------------------------
def test_device_frame_is_the_approach_frame_and_inverts(small_anatomy):
    m = DeviceMapping.for_anatomy(small_anatomy)
    home = m.to_world((0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))
    np.testing.assert_allclose(home.tip_position, small_anatomy.external_os - 0.02 * m.frame[:, 0])
    np.testing.assert_allclose(home.axis, small_anatomy.geometry.approach_direction)
    pose = ScopePose.make(small_anatomy.external_os + [0.004, 0.001, -0.002], [0.9, 0.1, -0.3])
    p, q = m.to_device(pose)
    back = m.to_world(p, q)
    np.testing.assert_allclose(back.tip_position, pose.tip_position, atol=1e-12)
    np.testing.assert_allclose(back.axis, pose.axis, atol=1e-12)
    np.testing.assert_allclose(m.force_to_device(m.frame[:, 0] * 2.0), [2.0, 0.0, 0.0], atol=1e-12)
    far = m.to_world((1.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))  # 1 m out: clipped to the 0.1 m workspace
    assert np.linalg.norm(far.tip_position - m.origin_m) == pytest.approx(0.1)
    for axis in ([1, 0, 0], [0, 1, 0], [0.3, -0.4, 0.866], [-1, 0, 0]):
        a = np.asarray(axis, float) / np.linalg.norm(axis)
        np.testing.assert_allclose(axis_from_quaternion(quaternion_from_axis(a)), a, atol=1e-12)


# --- the force loop (no sockets, made-up clock) -------------------------------------------------------------
@pytest.fixture()
def loop(small_anatomy):
    return ForceLoop(DeviceMapping.for_anatomy(small_anatomy), config=BridgeConfig(engage_s=0.0))


def _snap(wall: float, centre, velocity=(0.0, 0.0, 0.0), **kw) -> Snapshot:
    base = dict(seq=1, wall_time_s=wall, physics_time_s=1.0, centre_m=np.asarray(centre, float),
                velocity_m_s=np.asarray(velocity, float), axis=np.array([1.0, 0.0, 0.0]),
                tissue_force_n=np.zeros(3), n_contacts=0, failed=False, unstable=False)
    return Snapshot(**{**base, **kw})


def _send(loop, seq, t, position=(0.0, 0.0, 0.0), addr=CLIENT, quaternion=(1.0, 0.0, 0.0, 0.0)):
    loop.on_datagram(encode_pose(seq, t, position, quaternion), addr, t)


def _hand_centre(loop):
    cmd = loop.command(loop._pose_rx)
    return cmd.tip_position - R * cmd.axis


def test_force_is_the_virtual_coupling_spring_in_the_device_frame(loop):
    _send(loop, 0, 10.0, position=(0.001, 0.0, 0.0))  # the hand 1 mm ahead of where the tool is held back
    tool = _hand_centre(loop) - loop.mapping.frame[:, 0] * 1e-3
    packet, addr = loop.tick(10.0005, _snap(10.0, tool, n_contacts=2))
    f = decode_force(packet)
    assert addr == CLIENT and f.ack_seq == 0 and f.flags & FLAG_CONTACT
    np.testing.assert_allclose(f.force_n, [-K * 1e-3, 0.0, 0.0], atol=1e-9)  # pushes the hand back: -2 N


def test_the_tool_is_extrapolated_by_its_velocity_at_most_two_physics_steps(loop):
    _send(loop, 0, 10.0)
    hand = _hand_centre(loop)
    v = loop.mapping.frame[:, 0] * 0.03  # the tool moving at 30 mm/s
    f1 = loop.force(10.004, _snap(10.0, hand, v))[0]  # 4 ms after the snapshot
    np.testing.assert_allclose(f1, [K * 0.03 * 0.004, 0.0, 0.0], atol=1e-9)
    f2 = loop.force(10.045, _snap(10.0, hand, v))[0]  # 45 ms: capped at 2/150 s
    np.testing.assert_allclose(f2, [K * 0.03 * 2 / 150, 0.0, 0.0], atol=1e-9)


def test_stale_pose_stale_physics_and_instability_render_zero(loop):
    _send(loop, 0, 10.0, position=(0.01, 0.0, 0.0))
    tool = _hand_centre(loop) - loop.mapping.frame[:, 0] * 1e-3
    assert np.linalg.norm(loop.force(10.01, _snap(10.0, tool))[0]) > 1.0
    f, flags = loop.force(10.051, _snap(10.05, tool))  # 51 ms without a pose (timeout 50 ms)
    assert not f.any() and flags & FLAG_STALE_POSE
    _send(loop, 1, 10.06, position=(0.01, 0.0, 0.0))
    f, flags = loop.force(10.07, _snap(9.9, tool))  # the physics silent for 170 ms (timeout 100 ms)
    assert not f.any() and flags & FLAG_STALE_PHYSICS and not flags & FLAG_STALE_POSE
    f, flags = loop.force(10.2, _snap(9.9, tool))  # both silent: both said (a fresh-clone CI run, 2026-12-21,
    assert not f.any() and flags & FLAG_STALE_PHYSICS and flags & FLAG_STALE_POSE  # saw only the physics flag)
    f, flags = loop.force(10.07, _snap(10.07, tool, unstable=True))
    assert not f.any() and flags & FLAG_UNSTABLE


def test_force_is_clamped_to_the_device_maximum_keeping_its_direction(small_anatomy):
    loop = ForceLoop(DeviceMapping.for_anatomy(small_anatomy), config=BridgeConfig(engage_s=0.0, max_force_n=3.0))
    _send(loop, 0, 1.0)
    tool = _hand_centre(loop) + np.array([0.0, 0.0, -0.01])  # 10 mm: 20 N unclamped
    f, flags = loop.force(1.001, _snap(1.0, tool))
    assert np.linalg.norm(f) == pytest.approx(3.0) and flags & FLAG_CLAMPED
    np.testing.assert_allclose(f / 3.0, loop.mapping.force_to_device([0.0, 0.0, -1.0]), atol=1e-12)


def test_force_ramps_up_after_engaging(small_anatomy):
    loop = ForceLoop(DeviceMapping.for_anatomy(small_anatomy), config=BridgeConfig(engage_s=0.5))
    _send(loop, 0, 1.0)
    tool = _hand_centre(loop) + loop.mapping.frame[:, 0] * 1e-3
    for seq in range(1, 250):  # the hand keeps sending every 1 ms
        _send(loop, seq, 1.0 + seq * 1e-3)
    f, flags = loop.force(1.25, _snap(1.25, tool))  # half-way through the 0.5 s ramp
    for seq in range(250, 601):
        _send(loop, seq, 1.0 + seq * 1e-3)
    f_full, flags_full = loop.force(1.6, _snap(1.6, tool))
    assert f[0] == pytest.approx(0.5 * f_full[0]) and flags & FLAG_ENGAGING and not flags_full & FLAG_ENGAGING


def test_bad_datagrams_are_counted_and_never_raise(loop):
    rng = np.random.default_rng(0)
    _send(loop, 100, 1.0)
    t = 1.0
    for _n in range(400):  # garbage of every size, one every 1 ms (within the flood budget)
        t += 1e-3
        loop.on_datagram(rng.bytes(int(rng.integers(0, 200))), CLIENT, t)
    loop.on_datagram(b"", CLIENT, t)
    loop.on_datagram(encode_pose(1, 0.0, (0, 0, 0), (1, 0, 0, 0))[:40], CLIENT, t + 1e-3)  # short
    _send(loop, 102, t + 2e-3)
    _send(loop, 101, t + 3e-3)  # older than 102: out of order
    _send(loop, 103, t + 4e-3, addr=("127.0.0.1", 40001))  # another address while the client is active
    c = loop.counters
    assert c.malformed == 402 and c.out_of_order == 1 and c.foreign == 1 and c.accepted == 2
    assert loop.command(t + 4e-3) is not None and loop._pose_seq == 102 and loop.client == CLIENT


def test_a_flood_is_cut_by_the_token_bucket(loop):
    for seq in range(1000):  # 1000 valid poses in the same instant
        _send(loop, seq, 5.0)
    c = loop.counters
    assert c.accepted == loop.config.flood_burst and c.flood == 1000 - loop.config.flood_burst
    assert c.superseded == loop.config.flood_burst - 1  # none of them reached a tick but the newest


def test_a_client_that_leaves_stops_getting_packets_and_another_may_take_over(loop):
    _send(loop, 0, 1.0)
    assert loop.tick(1.5, _snap(1.5, np.zeros(3))) is not None
    assert loop.tick(2.01, _snap(2.0, np.zeros(3))) is None  # client timeout 1 s: nothing more is sent
    assert loop.engagement == 1
    _send(loop, 0, 2.5, addr=("127.0.0.1", 40001))
    packet, addr = loop.tick(2.501, _snap(2.5, np.zeros(3)))
    assert addr == ("127.0.0.1", 40001) and loop.engagement == 2


# --- end to end -----------------------------------------------------------------------------------------------
def test_simulated_device_against_a_real_bridge(small_params):
    cfg = BridgeConfig(max_force_n=4.0)
    with HapticBridge(small_params, port=0, config=cfg) as bridge:
        assert bridge.sock.getsockname()[0] == "127.0.0.1"
        stop = threading.Event()
        server = threading.Thread(target=bridge.serve, kwargs={"should_stop": stop.is_set})
        server.start()
        try:
            device = SimulatedDevice(bridge.mapping, scripted_motion(bridge.anatomy, speed_m_s=8e-3))
            rec = device.run(bridge.address, 2.5, stop_sending_after_s=2.0, listen_after_s=0.3)
        finally:
            stop.set()
            server.join()
        stats = bridge.stats()
    assert len(rec.received_s) > 500 and stats["physics_steps"] > 10
    assert np.all(np.diff(rec.ack_seq) >= 0) and np.all(np.diff(rec.seq) > 0)
    mags = np.linalg.norm(rec.force_n, axis=1)
    assert np.isfinite(mags).all() and mags.max() <= 4.0 + 1e-9
    # well past the 50 ms pose timeout after the last pose: the device's receive times lag the bridge's sends when
    # the machine is busy (a fresh-clone run, 2026-12-21, read non-stale packets 60 ms after its last pose)
    silent = rec.received_s > rec.sent_s[-1] + 0.25
    assert silent.sum() > 20 and not mags[silent].any() and np.all(rec.flags[silent] & FLAG_STALE_POSE)
    assert stats["dropped"] == 0 and stats["accepted"] == len(rec.sent_s)


def test_bridge_reports_a_port_in_use(small_params):
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("127.0.0.1", 0))
        with pytest.raises(BridgeError, match="cannot listen on 127.0.0.1"):
            HapticBridge(small_params, port=taken.getsockname()[1]).start()


@pytest.mark.parametrize("args, field", [(["--rate-hz", "5"], "--rate-hz"), (["--port", "70000"], "--port"),
                                         (["--max-force-n", "-1"], "--max-force-n"),
                                         (["--host", "localhost:1"], "--host"), (["--tissue", "x"], "--tissue")])
def test_haptic_cli_bad_options_exit_2_naming_the_option(args, field):
    from hysteroguide.cli import app

    r = CliRunner().invoke(app, ["haptic", *args])
    assert r.exit_code == 2 and field in r.output and len(r.output.strip().splitlines()) == 1


def test_haptic_cli_serves_and_stops():
    from hysteroguide.cli import app

    small = ["--set", "target_tetrahedra=500", "--set", "target_collision_triangles=1500",
             "--set", "target_visual_faces=4000"]
    r = CliRunner().invoke(app, ["haptic", "--port", "0", "--duration-s", "1", *small])
    assert r.exit_code == 0, r.output
    assert "udp://127.0.0.1:" in r.output and "stopped: " in r.output and "0 dropped" in r.output
