"""Helpers of the somod serve tests: a server process on a free port of 127.0.0.1, and a
line-framed JSON connection with timeouts (every wait is bounded)."""
import json
import os
import select
import signal
import socket
import subprocess
import time


def world(name):
    return os.path.join(os.environ["SOMOD_SAMPLES"], "worlds", name + ".world.json")


class Server:
    """somod serve --listen 127.0.0.1:0 ... as a subprocess; stop() sends SIGTERM."""

    def __init__(self, *args):
        self.proc = subprocess.Popen(
            [os.environ["SOMOD"], "serve", "--listen", "127.0.0.1:0", *map(str, args)],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        ready, _, _ = select.select([self.proc.stdout], [], [], 30)
        assert ready, "somod serve did not start"
        line = self.proc.stdout.readline()
        assert line.startswith("listening on 127.0.0.1:"), line + self.proc.stderr.read()
        self.port = int(line.strip().rsplit(":", 1)[1])
        self.url = "tcp://127.0.0.1:%d" % self.port

    def rss_kib(self):
        with open("/proc/%d/status" % self.proc.pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        return 0

    def alive(self):
        return self.proc.poll() is None

    def stop(self, sig=signal.SIGTERM, timeout=30):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        try:
            self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            raise AssertionError("somod serve did not stop within %d s" % timeout)
        self.log = self.proc.stderr.read()
        return self.proc.returncode


class Conn:
    """One connection; every receive waits at most `timeout` seconds."""

    def __init__(self, port, timeout=20):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        self.buf = b""

    def send_raw(self, data):
        self.sock.sendall(data)

    def send(self, obj):
        self.sock.sendall(json.dumps(obj).encode() + b"\n")

    def recv(self):
        while b"\n" not in self.buf:
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                raise EOFError("closed by the server")
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return json.loads(line)

    def call(self, obj):
        self.send(obj)
        return self.recv()

    def closed(self):
        """Whether the server closed the connection (after any frames still buffered)."""
        try:
            while True:
                chunk = self.sock.recv(1 << 16)
                if not chunk:
                    return True
                self.buf += chunk
        except (ConnectionResetError, BrokenPipeError):
            return True
        except socket.timeout:
            return False

    def hello(self, **extra):
        answer = self.call({"type": "hello", "versions": [1], "capabilities": ["retina-images"], **extra})
        assert answer["type"] == "hello", answer
        return answer

    def close(self):
        self.sock.close()


def query(agent=0, tick=0, **extra):
    q = {"type": "query", "agent": agent, "tick": tick, "time": tick * 0.02,
         "pose": {"x": -1.0, "y": 0.0, "yaw": 0.0, "tilt": 0.3}}
    q.update(extra)
    return q


def wait_for(predicate, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.05)
    return predicate()
