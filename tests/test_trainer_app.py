"""The web trainer's server without a browser: protocol, command mapping, security, and a whole trial over the
websocket (small anatomy, scripted agent, a short time limit)."""

from __future__ import annotations

import json
import math
import time

import numpy as np
import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402
from starlette.websockets import WebSocketDisconnect  # noqa: E402

from hysteroguide.app import Resources, TrainerConfig, create_app  # noqa: E402
from hysteroguide.app.protocol import (  # noqa: E402
    InputMsg,
    ProtocolError,
    StartMsg,
    decode_frame,
    encode_frame,
    parse_client_message,
)
from hysteroguide.app.session import TRAINEE_DATASET_ID, trainee_folder_name  # noqa: E402
from hysteroguide.app.trial import scope_axes_to_action  # noqa: E402
from hysteroguide.envs.config import EnvConfig  # noqa: E402
from hysteroguide.instructor.cues import scope_frame  # noqa: E402
from trainer_client import run_trial  # noqa: E402

TOKEN = "test-token-0123456789"
BASE = "http://127.0.0.1:8000"
WS_HEADERS = {"origin": BASE, "host": "127.0.0.1:8000"}


@pytest.fixture(scope="module")
def resources(small_anatomy, small_demos, tmp_path_factory):
    from hysteroguide.envs.scripted import CentrelinePolicy
    from hysteroguide.instructor import ExpertCohort

    cohort = ExpertCohort.from_demos(small_demos[0])
    config = TrainerConfig(data_dir=tmp_path_factory.mktemp("trainer-data"), token=TOKEN, port=8000,
                           max_messages_per_s=400.0, burst_messages=200)
    return Resources(anatomy=small_anatomy, policy=CentrelinePolicy(small_anatomy), cohort=cohort, config=config,
                     env_config=EnvConfig(max_episode_time_s=1.0))


@pytest.fixture(scope="module")
def client(resources):
    return TestClient(create_app(resources), base_url=BASE)


# --- protocol ---------------------------------------------------------------------------------------------------
def test_valid_messages_parse():
    m = parse_client_message('{"type":"input","axes":[1,0,-0.5,0,0.25],"seq":3,"t_ms":12.5}', 4096)
    assert isinstance(m, InputMsg) and m.axes == [1.0, 0.0, -0.5, 0.0, 0.25] and m.seq == 3
    s = parse_client_message('{"type":"start","trainee":"Ann","cues":"none","optics_deg":30}', 4096)
    assert isinstance(s, StartMsg) and s.cues == "none" and s.view == "trainee"


@pytest.mark.parametrize("text, where", [
    ("{not json", "not valid JSON"),
    ("[1, 2]", "JSON object"),
    ('{"type":"fly"}', "type"),
    ('{"type":"input","axes":[1,0,0,0],"seq":1}', "axes"),
    ('{"type":"input","axes":[NaN,0,0,0,0],"seq":1}', "axes.0"),
    ('{"type":"input","axes":[Infinity,0,0,0,0],"seq":1}', "axes.0"),
    ('{"type":"input","axes":[2,0,0,0,0],"seq":1}', "axes.0"),
    ('{"type":"input","axes":["1",0,0,0,0],"seq":1}', "axes.0"),
    ('{"type":"input","axes":[0,0,0,0,0],"seq":-1}', "seq"),
    ('{"type":"start","trainee":""}', "trainee"),
    ('{"type":"start","trainee":"a","cues":"loud"}', "cues"),
    ('{"type":"ack","seq":1,"extra":true}', "extra"),
])
def test_bad_messages_are_refused_with_the_field(text, where):
    with pytest.raises(ProtocolError, match=where.replace(".", r"\.")):
        parse_client_message(text, 4096)


def test_oversized_message_is_refused_before_parsing():
    with pytest.raises(ProtocolError, match="over the limit"):
        parse_client_message('{"type":"ack","seq":1}' + " " * 5000, 4096)


def test_frame_round_trip_and_alignment():
    pos = np.arange(30, dtype=np.float32).reshape(10, 3) * 1e-3
    data = encode_frame({"seq": 7, "t": 0.5, "bad": math.nan, "name": "é"}, pos)
    header, back = decode_frame(data)
    assert header == {"seq": 7, "t": 0.5, "bad": None, "name": "é"}
    assert np.array_equal(back, pos)
    assert (len(data) - pos.nbytes) % 4 == 0  # float32 positions start on a 4-byte boundary (a JS Float32Array view)


# --- the person's command ---------------------------------------------------------------------------------------
def test_scope_frame_command_maps_to_the_env_action():
    axis = np.array([np.cos(0.3), 0.0, np.sin(0.3)])
    right, up, forward = scope_frame(axis)
    assert np.allclose(scope_axes_to_action([1, 0, 0, 0, 0], axis)[:3], forward, atol=1e-6)
    assert np.allclose(scope_axes_to_action([0, 1, 0, 0, 0], axis)[:3], right, atol=1e-6)
    assert np.allclose(scope_axes_to_action([0, 0, -1, 0, 0], axis)[:3], -up, atol=1e-6)
    a = scope_axes_to_action([1, 1, 0, 1, 1], axis)
    assert np.linalg.norm(a[:3]) == pytest.approx(1.0, abs=1e-6)  # full speed in any direction, not sqrt(2)
    assert a[3] == 1.0 and a[4] == -1.0  # tilt up = +pitch; turning the view right = negative yaw
    assert np.all(np.isfinite(scope_axes_to_action([np.nan, 0, 0, 0, 0], axis)))


def test_trainee_names_become_safe_folder_names():
    assert trainee_folder_name("../../etc/passwd") == "etc_passwd"
    assert trainee_folder_name("Ann Smith") == "Ann_Smith"
    assert trainee_folder_name("..") == "trainee"
    assert trainee_folder_name("Zoë/../x") == "Zo_x"
    assert len(trainee_folder_name("a" * 100)) == 40


# --- security ---------------------------------------------------------------------------------------------------
def test_health_needs_no_token_but_everything_else_does(client):
    assert client.get("/healthz").status_code == 200
    fresh = TestClient(client.app, base_url=BASE)
    assert fresh.get("/").status_code == 401
    assert fresh.get("/?token=wrong-token-xxxxxxxx").status_code == 401
    assert fresh.get("/static/main.js").status_code == 401
    assert fresh.get("/api/scene").status_code == 401
    page = fresh.get(f"/?token={TOKEN}")
    assert page.status_code == 200 and "hysteroguide trainer" in page.text
    assert "frame-ancestors 'none'" in page.headers["content-security-policy"]
    assert fresh.get("/static/main.js").status_code == 200  # the HttpOnly cookie carries the token


def test_foreign_host_is_refused(client):
    r = client.get(f"/?token={TOKEN}", headers={"host": "evil.example:8000"})
    assert r.status_code == 400


@pytest.mark.parametrize("path", ["/static/..%2F..%2F..%2Fpyproject.toml", "/static/.hidden", "/static/nope.js",
                                  "/reports/..%2F..%2Fx/trial-001/assessment.html",
                                  "/reports/Ann/trial-001/..%2Fassessment.json", "/reports/Ann/trial-001/secret.txt"])
def test_no_path_traversal(client, path):
    assert client.get(path + ("&" if "?" in path else "?") + f"token={TOKEN}").status_code == 404


def _ws(client, token=TOKEN, headers=WS_HEADERS):
    return client.websocket_connect(f"/ws?token={token}", headers=headers)


@pytest.mark.parametrize("token, headers", [
    ("wrong-token-xxxxxxxxxx", WS_HEADERS),
    ("", WS_HEADERS),
    (TOKEN, {"origin": "http://evil.example", "host": "127.0.0.1:8000"}),
    (TOKEN, {"host": "127.0.0.1:8000"}),  # no Origin at all
    (TOKEN, {"origin": "http://evil.example:8000", "host": "evil.example:8000"}),  # DNS rebinding
])
def test_websocket_refuses_wrong_token_origin_or_host(client, token, headers):
    with pytest.raises(WebSocketDisconnect) as exc, _ws(client, token, headers):
        pass
    assert exc.value.code == 1008


@pytest.mark.parametrize("payload, code", [
    ("{not json", 1008),
    ('{"type":"input","axes":[NaN,0,0,0,0],"seq":1}', 1008),
    ('{"type":"input","axes":"fast","seq":1}', 1008),
    ('{"type":"ack","seq":1}' + " " * 10_000, 1009),
])
def test_malformed_messages_close_the_connection_and_the_server_lives(client, payload, code):
    with _ws(client) as ws:
        assert json.loads(ws.receive_text())["type"] == "welcome"
        ws.send_text(payload)
        with pytest.raises(WebSocketDisconnect) as exc:
            ws.receive_text()
        assert exc.value.code == code and exc.value.reason
    assert client.get("/healthz").status_code == 200
    with _ws(client) as ws:  # the next connection is served as usual
        assert json.loads(ws.receive_text())["type"] == "welcome"


def test_a_flood_of_messages_is_cut_off(client):
    with _ws(client) as ws:
        ws.receive_text()
        with pytest.raises(WebSocketDisconnect) as exc:
            for i in range(2000):
                ws.send_text(json.dumps({"type": "ack", "seq": i}))
            ws.receive_text()
        assert exc.value.code == 1008 and "rate limit" in exc.value.reason


# --- a whole trial ----------------------------------------------------------------------------------------------
def test_a_trial_streams_frames_ends_and_is_recorded_and_assessed(client, resources, small_anatomy):
    from hysteroguide.datasets import load_demos
    from hysteroguide.instructor import assess

    with _ws(client) as ws:
        ws.receive_text()
        frames, texts = run_trial(ws, "Ann Smith")
    assert texts[0]["type"] == "trial_started" and texts[0]["trainee"] == "Ann_Smith" and texts[0]["trial"] == 1
    end = texts[-1]
    assert end["type"] == "trial_end" and end["outcome"] == "time_limit", end.get("error")
    assert len(frames) >= 20  # 1 s at 30 Hz, whatever the send window dropped
    first, last = frames[0][0], frames[-1][0]
    assert last["tip"][0] > first["tip"][0] + 5e-3  # 'advance' moved the scope along +x (~1 mm per step)
    assert frames[-1][1].shape == (small_anatomy.visual.vertices.shape[0], 3)
    assert last["guidance"]["zone"] in ("green", "amber", "red", "stop")
    # the attempt is in the trainee's Minari dataset, with its Trajectory, and assesses like any other
    demos = load_demos(resources.config.data_dir / "Ann_Smith", TRAINEE_DATASET_ID)
    assert len(demos) == 1 and demos[0].outcome == "time_limit"
    traj = demos[0].load_trajectory()
    again = assess(traj, resources.cohort).to_dict()
    sent = end["assessment"]["metrics"]["max_force_N"]["value"]
    assert again["metrics"]["max_force_N"]["value"] == pytest.approx(sent)
    assert end["summary"][0]["trial"] == 1
    assert client.get(end["files"]["assessment_html"] + f"?token={TOKEN}").status_code == 200


def test_two_sessions_do_not_cross(client):
    with _ws(client) as a, _ws(client) as b:
        a.receive_text()
        b.receive_text()
        fa, ta = run_trial(a, "alice", axes=(1, 0, 0, 0, 0))
        fb, tb = run_trial(b, "bob", axes=(-1, 0, 0, 0, 0))
    assert ta[0]["trainee"] == "alice" and tb[0]["trainee"] == "bob"
    assert fa[-1][0]["tip"][0] > fa[0][0]["tip"][0] and fb[-1][0]["tip"][0] < fb[0][0]["tip"][0]


def test_a_physics_failure_ends_the_trial_with_a_message_not_the_server(client, monkeypatch):
    from hysteroguide.envs.cervical_passage import CervicalPassageEnv

    real_step = CervicalPassageEnv.step
    calls = {"n": 0}

    def failing_step(self, action):
        calls["n"] += 1
        if calls["n"] == 5:
            raise FloatingPointError("the tissue blew up")
        return real_step(self, action)

    monkeypatch.setattr(CervicalPassageEnv, "step", failing_step)
    with _ws(client) as ws:
        ws.receive_text()
        _, texts = run_trial(ws, "crash")
    assert texts[-1]["type"] == "trial_end" and texts[-1]["outcome"] == "error"
    assert "the tissue blew up" in texts[-1]["error"]
    assert client.get("/healthz").status_code == 200


def test_a_client_that_goes_away_frees_its_session_and_env(client, resources):
    with _ws(client) as ws:
        ws.receive_text()
        ws.send_text(json.dumps({"type": "start", "trainee": "leaver"}))
        while ws.receive().get("bytes") is None:  # wait for the first frame
            pass
    pool = resources.pool
    t0 = time.monotonic()
    while time.monotonic() - t0 < 10 and (client.app.state.sessions or pool._made - len(pool._free)):
        time.sleep(0.05)
    assert not client.app.state.sessions
    assert resources.pool._made == len(resources.pool._free)  # every env is back in the pool
