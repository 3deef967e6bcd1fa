"""somod run --perception tcp://...: the trace is the in-process one, byte for byte, with
the oracle and with the retinas; a lost or missing service fails the run with exit 1."""
import socket
import threading

import pytest

from serve_util import Conn, Server, world


@pytest.fixture(scope="module")
def server():
    s = Server("--threads", "2")
    yield s
    assert s.stop() == 0, s.log


@pytest.mark.parametrize("perceiver", ["oracle", "retina"])
def test_remote_trace_is_the_local_one(somod, server, tmp_path, perceiver):
    local, remote = tmp_path / "local.jsonl", tmp_path / "remote.jsonl"
    args = ["run", world("grasp"), "--perceiver", perceiver, "--seed", "5", "--seconds", "25", "-q"]
    r = somod(*args, "--trace", local)
    assert r.returncode in (0, 1), r.stderr
    code = r.returncode
    r = somod(*args, "--trace", remote, "--perception", server.url)
    assert r.returncode == code, r.stdout + r.stderr
    assert local.read_bytes() == remote.read_bytes()
    assert len(local.read_text().splitlines()) > 100


def test_declare_by_definition_gives_the_same_ids(server, samples):
    import json
    import os
    with open(world("grasp")) as f:
        definition = json.load(f)
    files = {}
    for o in definition["objects"]:
        with open(os.path.join(samples, "worlds", o["file"])) as f:
            files[o["file"]] = json.load(f)
    for a in definition["agents"]:
        if "mission" in a:
            with open(os.path.join(samples, "worlds", a["mission"])) as f:
                files[a["mission"]] = f.read()
    c = Conn(server.port)
    c.hello()
    by_definition = c.call({"type": "declare", "world": {"definition": definition, "files": files}})
    by_file = c.call({"type": "declare", "world": {"file": world("grasp")}})
    assert by_definition["type"] == "declared", by_definition
    assert by_definition["objects"] == by_file["objects"]
    bad = c.call({"type": "declare", "world": {"definition": definition, "files": {"/etc/passwd": "x"}}})
    assert bad["code"] == "bad-message"
    c.close()


def test_no_service_fails_the_run(somod):
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # nobody listens there now
    r = somod("run", world("grasp"), "--perception", "tcp://127.0.0.1:%d" % port, "-q")
    assert r.returncode == 1
    assert "cannot connect to the perception service" in r.stderr


def test_a_lost_service_fails_the_run(somod, server):
    """A proxy that passes 30 frames to the server, then cuts the connection."""
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)
    listener.settimeout(30)

    def proxy():
        client, _ = listener.accept()
        upstream = socket.create_connection(("127.0.0.1", server.port), timeout=30)
        client.settimeout(30)
        buf = b""
        for _ in range(30):
            while b"\n" not in buf:
                chunk = client.recv(65536)
                if not chunk:
                    return
                buf += chunk
            line, buf = buf.split(b"\n", 1)
            upstream.sendall(line + b"\n")
            answer = b""
            while not answer.endswith(b"\n"):
                answer += upstream.recv(65536)
            client.sendall(answer)
        client.close()
        upstream.close()

    t = threading.Thread(target=proxy)
    t.start()
    r = somod("run", world("grasp"), "--perception", "tcp://127.0.0.1:%d" % listener.getsockname()[1], "-q")
    t.join(30)
    listener.close()
    assert r.returncode == 1, r.stdout + r.stderr
    assert "perception service failed at tick 28" in r.stderr, r.stderr
    assert "lost the connection" in r.stderr
