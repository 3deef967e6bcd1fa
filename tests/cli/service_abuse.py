#!/usr/bin/env python3
"""somod serve under load and abuse for a set time, then stops by itself.

Valid clients declare the grasp world and query without pause, checking every answer
against the one the same query got at the start (answers are deterministic for a seed).
Abusive clients at the same time connect and drop, send random bytes, malformed JSON,
wrong types, frames over the size limit, half frames, bad worlds and deep nesting, and
stall mid-frame. The server's resident memory is sampled every second.

Passes (exit 0) when the server never crashed, every valid query was answered correctly,
memory in the last quarter of the run is no higher than in the second quarter plus a small
margin (flat, not growing), and SIGTERM stops it cleanly. Prints a summary either way.

    service_abuse.py [--seconds 600] [--somod PATH] [--samples DIR] [--valid 4] [--abusive 6]
"""
import argparse
import json
import os
import random
import socket
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from serve_util import Conn, Server, query, world  # noqa: E402

MARGIN_KIB = 48 * 1024  # allocator slack allowed between the second and the last quarter


class Tally:
    def __init__(self):
        self.lock = threading.Lock()
        self.counts = {}
        self.failures = []

    def add(self, what, n=1):
        with self.lock:
            self.counts[what] = self.counts.get(what, 0) + n

    def fail(self, why):
        with self.lock:
            self.failures.append(why)


def fixed_query(i, tick, images):
    return query(agent=0, tick=tick, seq=i, seed=7, retina=images and tick % 3 == 0,
                 pose={"x": -1.0 + 0.01 * (tick % 50), "y": 0.0, "yaw": 0.0, "tilt": 0.3})


def valid_client(port, end, tally, perceiver):
    """Declares and queries until the end; every answer must equal the first one for it."""
    reference = {}
    while time.monotonic() < end:
        try:
            c = Conn(port, timeout=30)
            c.hello()
            d = c.call({"type": "declare", "seq": 0, "world": {"file": world("grasp")},
                        "perceiver": perceiver})
            if d.get("type") != "declared":
                tally.fail("declare refused: %s" % d)
                return
            for i in range(200):
                if time.monotonic() >= end:
                    break
                tick = i % 30
                a = c.call(fixed_query(i, tick, perceiver == "retina"))
                if a.get("type") != "perceived":
                    tally.fail("query %d got %s" % (i, json.dumps(a)[:200]))
                    return
                a.pop("seq", None)
                key = (perceiver, tick)
                if key not in reference:
                    reference[key] = a
                elif reference[key] != a:
                    tally.fail("query at tick %d answered differently" % tick)
                    return
                tally.add("valid queries answered")
            c.call({"type": "goodbye"})
            c.close()
            tally.add("valid sessions")
        except (OSError, EOFError, ValueError) as e:
            tally.fail("valid client: %r" % e)
            return


def abuse_once(port, rng, tally):
    kind = rng.choice(["drop", "bytes", "json", "types", "oversize", "half", "world", "deep",
                       "stall", "flood"])
    try:
        s = socket.create_connection(("127.0.0.1", port), timeout=10)
    except OSError as e:
        tally.fail("cannot connect: %r" % e)
        return
    s.settimeout(5)
    hello = b'{"type":"hello","versions":[1]}\n'
    try:
        if kind == "drop":
            pass
        elif kind == "bytes":
            s.sendall(bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 4000))))
        elif kind == "json":
            frames = [b"{", b'{"type":', b"[]", b'"x"', b"{}", b'{"type":"hello","versions":[1]',
                      b"\xff\xfe\x00", b"null", b'{"type":"query","agent":"zero"}']
            s.sendall(hello + b"\n".join(rng.choice(frames) for _ in range(20)) + b"\n")
        elif kind == "types":
            frames = [{"type": "declare", "world": 5}, {"type": "query", "agent": -1},
                      {"type": "query", "agent": 0, "pose": {"x": "far"}},
                      {"type": "model", "file": 3}, {"type": "train", "views": -5},
                      {"type": "query", "agent": 0, "tick": 1e300, "time": "now"},
                      {"type": "declare", "world": {"definition": [], "files": 1}}]
            s.sendall(hello + b"".join(json.dumps(rng.choice(frames)).encode() + b"\n"
                                       for _ in range(20)))
        elif kind == "oversize":
            s.sendall(hello + b'{"type":"ping","pad":"' + b"x" * (2 << 20) + b'"}\n')
        elif kind == "half":
            s.sendall(hello + b'{"type":"query","agent":0,"tick":')
        elif kind == "world":
            bad = {"format": "somod-world", "version": 1, "objects": [{"file": "../nope.smobj"}]}
            s.sendall(hello + json.dumps({"type": "declare", "world": {
                "definition": bad, "files": {}}}).encode() + b"\n")
        elif kind == "deep":
            s.sendall(hello + b'{"type":"ping","x":' + b"[" * 5000 + b"]" * 5000 + b"}\n")
        elif kind == "stall":
            s.sendall(hello + b'{"type":')
            time.sleep(rng.uniform(0.1, 1.5))
        elif kind == "flood":
            s.sendall(hello + b'{"type":"ping"}\n' * 500)
        if rng.random() < 0.5:  # sometimes read what comes back, sometimes do not
            try:
                s.recv(1 << 16)
            except OSError:
                pass
        tally.add("abuse: " + kind)
    except OSError:
        tally.add("abuse: " + kind + " (cut off by the server)")
    finally:
        s.close()


def abusive_client(port, end, tally, seed):
    rng = random.Random(seed)
    while time.monotonic() < end:
        abuse_once(port, rng, tally)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=600)
    p.add_argument("--somod", default=os.environ.get("SOMOD"))
    p.add_argument("--samples", default=os.environ.get("SOMOD_SAMPLES"))
    p.add_argument("--valid", type=int, default=4)
    p.add_argument("--abusive", type=int, default=6)
    args = p.parse_args(argv)
    if not args.somod or not args.samples:
        p.error("--somod and --samples (or SOMOD and SOMOD_SAMPLES) are required")
    os.environ["SOMOD"], os.environ["SOMOD_SAMPLES"] = args.somod, args.samples

    server = Server("--read-timeout", "1", "--idle-timeout", "5", "--threads", "2",
                    "--max-clients", "64", "--max-queued", "8", "--quiet")
    tally = Tally()
    start = time.monotonic()
    end = start + args.seconds
    threads = [threading.Thread(target=valid_client, args=(server.port, end, tally, perceiver))
               for perceiver in (["oracle", "retina"] * args.valid)[:args.valid]]
    threads += [threading.Thread(target=abusive_client, args=(server.port, end, tally, k))
                for k in range(args.abusive)]
    for t in threads:
        t.daemon = True
        t.start()
    samples = []  # (seconds since start, resident KiB)
    while time.monotonic() < end and server.alive():
        samples.append((time.monotonic() - start, server.rss_kib()))
        time.sleep(1.0)
    for t in threads:
        t.join(60)
    crashed = not server.alive()
    code = server.stop() if not crashed else server.proc.returncode

    rss = [kib for _, kib in samples]
    q = max(1, len(rss) // 4)
    second, last = rss[q:2 * q] or rss, rss[-q:]
    flat = max(last) <= max(second) + MARGIN_KIB
    print("service_abuse: %.0f s, %d valid clients, %d abusive" %
          (time.monotonic() - start, args.valid, args.abusive))
    for what in sorted(tally.counts):
        print("  %-44s %d" % (what, tally.counts[what]))
    print("  resident memory: start %d KiB, peak %d KiB, second quarter max %d KiB, "
          "last quarter max %d KiB" % (rss[0], max(rss), max(second), max(last)))
    problems = list(tally.failures)
    if crashed:
        problems.append("the server died (exit %s): %s" % (code, server.proc.stderr.read()[-2000:]))
    elif code != 0:
        problems.append("the server exited %s on SIGTERM: %s" % (code, server.log[-2000:]))
    if os.environ.get("SOMOD_SANITIZER"):
        print("  (memory not judged: the %s sanitizer's allocator keeps freed memory in "
              "quarantine)" % os.environ["SOMOD_SANITIZER"])
    elif not flat:
        problems.append("memory grew: the last quarter reached %d KiB" % max(last))
    if tally.counts.get("valid queries answered", 0) == 0:
        problems.append("no valid query was answered")
    for why in problems:
        print("FAILED: " + why)
    print("service_abuse: " + ("passed" if not problems else "FAILED"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
