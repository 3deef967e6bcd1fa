"""somod serve: bad input gets error frames with codes and the server keeps serving; slow and
vanishing clients are cut off; 100 clients at once; memory stays bounded; SIGTERM answers
what is in flight. Real sockets on 127.0.0.1; every wait is bounded."""
import json
import os
import signal
import socket
import threading
import time

import pytest

from serve_util import Conn, Server, query, wait_for, world


@pytest.fixture(scope="module")
def server():
    s = Server("--read-timeout", "1", "--idle-timeout", "4", "--threads", "2",
               "--max-clients", "150", "--max-queued", "4")
    yield s
    assert s.stop() == 0, s.log


def declared(port, perceiver="oracle"):
    c = Conn(port)
    c.hello()
    d = c.call({"type": "declare", "seq": 1, "world": {"file": world("grasp")}, "perceiver": perceiver})
    assert d["type"] == "declared", d
    return c, d


def test_hello_declare_query(server):
    c, d = declared(server.port)
    assert [o["name"] for o in d["objects"]][:2] == ["counter", "cone"]
    assert d["agents"][0]["perceiver"] == "oracle"
    a = c.call(query(seq="q1"))
    assert a["type"] == "perceived" and a["seq"] == "q1" and a["agent"] == 0
    assert len(a["eyes"]["position"]) == 3
    for p in a["percepts"]:
        assert set(p) >= {"object", "class", "part", "whole", "position", "confidence"}
    assert c.call({"type": "goodbye"})["type"] == "goodbye"
    assert c.closed()


def test_errors_have_codes_and_the_connection_goes_on(server):
    c = Conn(server.port)
    assert c.call({"type": "query", "seq": 1})["code"] == "hello-required"
    c.hello()
    cases = [
        (b"{not json\n", "invalid-json"),
        (b"[1, 2]\n", "bad-frame"),
        (b"\"hello\"\n", "bad-frame"),
        (b"{\"type\": \"teleport\", \"seq\": 5}\n", "unknown-type"),
        (b"{\"seq\": 6}\n", "bad-message"),
        (b"{\"type\": \"x\", \"s\": \"\xff\xfe\"}\n", "invalid-json"),
        # Found by the protocol fuzzer: a number too large for a double was an "internal" error.
        (b"{\"type\": \"ping\", \"seq\": 3333e3333}\n", "invalid-json"),
        (b"[" * 5000 + b"]" * 5000 + b"\n", "bad-frame"),
        (json.dumps(query()).encode() + b"\n", "not-declared"),
        (b"{\"type\": \"declare\", \"world\": {\"file\": \"/nonexistent.world.json\"}}\n", "declare-failed"),
        (b"{\"type\": \"declare\", \"world\": {}}\n", "bad-message"),
    ]
    for raw, code in cases:
        c.send_raw(raw)
        answer = c.recv()
        assert answer["type"] == "error" and answer["code"] == code, (raw[:40], answer)
        assert answer["fatal"] is False and answer["message"]
    assert c.call({"type": "ping", "seq": 7}) == {"type": "pong", "seq": 7}
    c.close()


def test_query_errors_leave_the_session_usable(server):
    c, _ = declared(server.port)
    assert c.call(query(agent=7))["code"] == "bad-agent"
    assert c.call(query(field_of_view=0.1))["code"] == "view-mismatch"
    assert c.call(query(near=[999]))["code"] == "bad-object"
    assert c.call(query(instances=[{"id": 1, "actions": [1, 2, 3], "placed": []}]))["code"] == "bad-object"
    assert c.call({"type": "query", "agent": 0, "time": 0})["code"] == "bad-message"
    assert c.call(query(pose={"x": "far"}))["code"] == "bad-message"
    assert c.call({"type": "model", "file": "/nonexistent.yml"})["code"] == "model-failed"
    assert c.call(query())["type"] == "perceived"
    c.close()


def test_version_and_oversize_are_fatal(server):
    c = Conn(server.port)
    e = c.call({"type": "hello", "versions": [99]})
    assert e["code"] == "unsupported-version" and e["fatal"] is True
    assert c.closed()
    c = Conn(server.port)
    c.hello()
    c.send_raw(b"{\"type\": \"ping\", \"pad\": \"" + b"a" * (1100 * 1024))
    e = c.recv()
    assert e["code"] == "frame-too-large" and e["fatal"] is True
    assert c.closed()
    c = Conn(server.port)
    c.hello()  # the server goes on


def test_a_slow_client_is_cut_off_and_others_are_served(server):
    slow = Conn(server.port)
    slow.hello()
    result = {}

    def dribble():
        started = time.monotonic()
        try:
            for b in b"{\"type\": \"ping\"}\n":
                slow.send_raw(bytes([b]))
                time.sleep(0.25)
        except OSError:
            pass
        try:
            result["answer"] = slow.recv()
        except (EOFError, OSError) as e:
            result["answer"] = repr(e)
        result["seconds"] = time.monotonic() - started

    t = threading.Thread(target=dribble)
    t.start()
    c, _ = declared(server.port)
    for tick in range(30):
        assert c.call(query(tick=tick))["type"] == "perceived"
    t.join(15)
    assert not t.is_alive()
    assert result["answer"]["code"] == "timeout", result
    assert result["seconds"] < 4, result
    c.close()


def test_a_client_gone_mid_query_does_not_hurt(server):
    for _ in range(5):
        c, _ = declared(server.port, "retina")
        for tick in range(4):
            c.send(query(tick=tick, retina=True))
        c.sock.shutdown(socket.SHUT_RDWR)
        c.close()
    c, _ = declared(server.port)
    assert c.call(query())["type"] == "perceived"
    c.close()


def test_too_many_queued_requests_are_refused_not_buffered(server):
    c, _ = declared(server.port, "retina")
    # One write: the network thread dispatches every frame of a read before it can run the
    # completion that lowers the count, so the queue overflows however fast a query is (40
    # separate sends raced the workers, and a fast enough query left none busy).
    c.send_raw(b"".join(json.dumps(query(tick=seq, seq=seq)).encode() + b"\n" for seq in range(40)))
    answers = [c.recv() for _ in range(40)]
    assert {a["seq"] for a in answers} == set(range(40))
    busy = [a for a in answers if a["type"] == "error"]
    assert busy and all(a["code"] == "busy" for a in busy)
    assert len(busy) >= 30, len(busy)  # at most 4 queued per read of the socket
    assert c.call({"type": "ping"})["type"] == "pong"
    c.close()


def test_idle_clients_are_closed(server):
    c = Conn(server.port)
    c.hello()
    time.sleep(4.5)
    e = c.recv()
    assert e["code"] == "timeout" and e["fatal"]
    assert c.closed()


def test_100_clients_at_once_get_the_same_answers(server):
    answers, errors = {}, []

    def client(k):
        try:
            c, _ = declared(server.port, "retina")
            answers[k] = [c.call(query(tick=t))["percepts"] for t in range(5)]
            c.call({"type": "goodbye"})
            c.close()
        except Exception as e:  # reported below
            errors.append(repr(e))

    before = server.rss_kib()
    threads = [threading.Thread(target=client, args=(k,)) for k in range(100)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert not errors, errors[:3]
    assert len(answers) == 100
    assert all(a == answers[0] for a in answers.values())
    assert server.rss_kib() - before < 200 * 1024


def test_memory_stays_bounded_under_a_flood(server):
    # 360 MB of frames: on a loaded machine (or under a sanitizer) the server takes a while
    # to read them all, so the flooding clients wait long; the check is memory and life.
    def flood():
        c = Conn(server.port, timeout=180)
        c.hello()
        junk = b"{\"type\": \"ping\", \"pad\": \"" + b"x" * (900 * 1024) + b"\"\n"
        for _ in range(20):
            c.send_raw(junk)
        c.close()

    flood()  # warm up the allocator
    before = server.rss_kib()
    threads = [threading.Thread(target=flood) for _ in range(20)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(300)
    assert not any(t.is_alive() for t in threads), "the flood did not get through in 300 s"
    assert server.alive()
    # A sanitizer's allocator keeps freed memory in quarantine: judge memory without one.
    if not os.environ.get("SOMOD_SANITIZER"):
        assert server.rss_kib() - before < 150 * 1024
    c = Conn(server.port)
    c.hello()


def test_max_clients_and_tokens(tmp_path):
    token = tmp_path / "token"
    token.write_text("s3cret\n")
    s = Server("--max-clients", "2", "--token-file", token)
    try:
        a, b = Conn(s.port), Conn(s.port)
        a.hello(token="s3cret")
        b.hello(token="s3cret")
        c = Conn(s.port)
        e = c.recv()
        assert e["code"] == "server-full" and e["fatal"]
        assert c.closed()
        a.close()
        b.close()

        def wrong_token_refused():
            # The server frees the two places once it has seen the closes: on a loaded
            # machine that may take a while, and until then a third client is still refused.
            c = Conn(s.port)
            try:
                e = c.call({"type": "hello", "versions": [1], "token": "wrong"})
            except (OSError, EOFError):  # refused as full and closed before our hello
                return False
            if e.get("code") == "server-full":
                return False
            assert e["code"] == "unauthorized" and e["fatal"], e
            assert c.closed()
            return True

        assert wait_for(wrong_token_refused, 20)
        Conn(s.port).hello(token="s3cret")
    finally:
        assert s.stop() == 0
    assert "refused" in s.log and "unauthorized" in s.log


def test_off_loopback_needs_a_token(somod):
    r = somod("serve", "--listen", "0.0.0.0:0")
    assert r.returncode == 2 and "needs a token" in r.stderr


def test_signals_repeated_while_it_stops_still_end_in_a_clean_exit():
    # A supervisor that keeps signalling until the process is gone: the first signal stops
    # the server, the next close what is left, and none on the way out may kill it.
    for _ in range(5):
        s = Server()
        s.proc.send_signal(signal.SIGTERM)
        deadline = time.time() + 30
        while s.proc.poll() is None and time.time() < deadline:
            s.proc.send_signal(signal.SIGTERM)
            time.sleep(0.0005)
        assert s.proc.poll() == 0, s.proc.returncode
        assert "somod serve: stopped" in s.proc.stderr.read()


def test_sigterm_answers_the_queries_in_flight():
    s = Server("--threads", "1")
    c, _ = declared(s.port, "retina")
    for t in range(6):
        c.send(query(tick=t, seq=t))
    time.sleep(0.05)
    s.proc.terminate()
    frames = []
    while True:
        f = c.recv()
        frames.append(f)
        if f["type"] != "perceived":
            break
    assert frames[-1] == {"type": "goodbye", "reason": "shutting-down"} or frames[-1]["code"] == "shutting-down"
    assert [f["seq"] for f in frames if f["type"] == "perceived"] == list(range(len(frames) - 1))
    assert s.stop() == 0
    assert "SIGTERM" in s.log
