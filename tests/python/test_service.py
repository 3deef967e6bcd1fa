"""somod.PerceptionClient against a real `somod serve` on 127.0.0.1 (the executable named by
$SOMOD; skipped without one): declare, query, retina images, errors as ServiceError, and a
stopped server."""
import os
import select
import subprocess

import pytest

import somod


@pytest.fixture
def server():
    exe = os.environ.get("SOMOD")
    if not exe:
        pytest.skip("SOMOD (the somod executable) not set")
    proc = subprocess.Popen([exe, "serve", "--listen", "127.0.0.1:0", "--threads", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ready, _, _ = select.select([proc.stdout], [], [], 30)
    assert ready
    line = proc.stdout.readline()
    yield proc, "tcp://127.0.0.1:" + line.strip().rsplit(":", 1)[1]
    if proc.poll() is None:
        proc.terminate()
    proc.wait(30)


def test_declare_and_look(server, samples):
    _, url = server
    with somod.PerceptionClient(url) as client:
        assert client.hello["version"] == 1
        declared = client.declare_file(str(samples / "worlds" / "grasp.world.json"), "retina")
        names = [o["name"] for o in declared["objects"]]
        assert "cone" in names and declared["agents"][0]["perceiver"] == "retina"
        seen = client.query(0, 0, 0.0, {"x": -1.0, "y": 0.0, "yaw": 0.0, "tilt": 0.3}, retina=True)
        assert seen["type"] == "perceived"
        assert seen["retina"]["left"]["width"] == 128
        assert len(seen["retina"]["left"]["intensity"]) == 128
        with pytest.raises(somod.ServiceError) as e:
            client.query(5, 0, 0.0, {})
        assert e.value.code == "bad-agent"
        assert client.call({"type": "ping"})["type"] == "pong"
    assert not client.connected


def test_errors_before_declare_and_a_stopped_server(server):
    proc, url = server
    client = somod.PerceptionClient(url)
    with pytest.raises(somod.ServiceError) as e:
        client.query(0, 0, 0.0, {})
    assert e.value.code == "not-declared"
    assert client.request({"type": "warp"})["code"] == "unknown-type"
    proc.terminate()
    proc.wait(30)
    with pytest.raises(somod.ServiceError) as e:
        client.call({"type": "ping"})
    assert e.value.code == "connection-lost"
    with pytest.raises(somod.ServiceError) as e:
        somod.PerceptionClient(url, connect_timeout=2.0)
    assert e.value.code == "connect-failed"
