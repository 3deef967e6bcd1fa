#!/usr/bin/env python3
"""One table of Google Benchmark JSON outputs (scripts/bench): name, label, time,
throughput and the other counters of every benchmark; then the comparisons measured in the
same run (ours against the peer); then writes everything to one JSON file.

  bench_table.py OUT.json RESULT.json...
"""
import json
import re
import sys

THROUGHPUT = [  # counter, unit shown, scale
    ("bytes_per_second", "MB/s", 1e-6),
    ("items_per_second", "items/s", 1.0),
    ("Mrays/s", "Mrays/s", 1.0),
    ("Mpixels/s", "Mpixels/s", 1.0),
    ("ticks/s", "ticks/s", 1.0),
    ("qps", "queries/s", 1.0),
]
SKIP = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
        "iterations", "real_time", "cpu_time", "time_unit", "label", "family_index",
        "per_family_instance_index", "aggregate_name", "error_occurred", "error_message"}
TO_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def fmt(x):
    if x == 0:
        return "0"
    if abs(x) >= 1e5 or abs(x) < 1e-3:
        return "%.3g" % x
    return ("%.4g" % x) if abs(x) < 100 else "%.0f" % x


def seconds(b):
    return b["real_time"] * TO_SECONDS[b["time_unit"]]


def show_time(s):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if s >= scale:
            return "%.3g %s" % (s / scale, unit)
    return "%.3g ns" % (s / 1e-9)


def throughput(b):
    for key, unit, scale in THROUGHPUT:
        if key in b:
            return key, "%s %s" % (fmt(b[key] * scale), unit)
    return None, ""


def rows(results):
    out = []
    for r in results:
        binary = r["context"]["executable"].rsplit("/", 1)[-1]
        for b in r["benchmarks"]:
            if b.get("run_type") == "aggregate":
                continue
            key, tp = throughput(b)
            extra = {k: v for k, v in b.items()
                     if k not in SKIP and k != key and isinstance(v, (int, float))
                     and k not in ("agents", "bytes_per_second", "items_per_second")}
            out.append({"binary": binary, "name": b["name"], "label": b.get("label", ""),
                        "seconds": seconds(b), "throughput": tp, "counters": extra,
                        "error": b.get("error_message", ""), "raw": b})
    return out


def find(table, pattern):
    rx = re.compile(pattern)
    return [r for r in table if rx.search(r["name"])]


def comparisons(table):
    """Ours against the peer, from the same run: (what, ours, peer, ratio ours/peer)."""
    out = []

    def pair(what, ours, peer, key, bigger_is_better=True):
        if not ours or not peer or key(ours) is None or key(peer) is None or key(peer) == 0:
            return
        out.append({"what": what, "ours": key(ours), "peer": key(peer),
                    "ratio": key(ours) / key(peer), "higher_is_better": bigger_is_better})

    rate = lambda counter: (lambda r: r["raw"].get(counter))
    for i, name in enumerate(("cone", "door", "printer")):
        ours = find(table, r"^BM_ReadAndValidateObject/%d$" % i)
        peer = find(table, r"^BM_RawJsonParse/%d$" % i)
        pair("formats: read+validate vs raw nlohmann parse, %s (MB/s)" % name,
             ours[0] if ours else None, peer[0] if peer else None,
             lambda r: r["raw"].get("bytes_per_second", 0) * 1e-6)
    for clients in (1, 8, 64):
        ours = find(table, r"^BM_RemoteLook/%d/" % clients)
        peer = find(table, r"^BM_InProcessLook/%d/" % clients)
        pair("service: remote vs in-process, %d clients (queries/s)" % clients,
             ours[0] if ours else None, peer[0] if peer else None, rate("qps"))
    for r in find(table, r"^BM_Retina/\d+/\d+/\d+/0$"):
        base = r["name"].rsplit("/", 1)[0]
        size = "%sx%s px, %s objects" % tuple(base.split("/")[1:4])
        # RayMode: 0 single, 3 packets of 4, 1 of 8, 4 of 16, 2 one stream.
        for mode, what in ((3, "packets of 4"), (1, "packets of 8"), (4, "packets of 16"),
                           (2, "stream")):
            ours = find(table, "^" + re.escape(base) + "/%d$" % mode)
            pair("rays: %s vs one by one, %s (Mrays/s)" % (what, size),
                 ours[0] if ours else None, r, rate("Mrays/s"))
    for r in find(table, r"^BM_EmbreeDepth/"):
        peer = find(table, "^BM_GlDepth/" + re.escape(r["name"].split("/", 1)[1]))
        objects, px = r["name"].split("/")[1:3]
        pair("2D depth: Embree rays vs OpenGL Z-buffer + read-back, %sx%s px, %s objects "
             "(Mpixels/s)" % (px, px, objects), r, peer[0] if peer and not peer[0]["error"]
             else None, rate("Mpixels/s"))
    retina = [r for r in find(table, r"^BM_TickRetina/") if "p99_ms" in r["counters"]]
    fits = [int(r["raw"]["agents"]) for r in retina if r["counters"]["p99_ms"] < 33.0]
    if retina:
        out.append({"what": "runtime: largest agent count measured with p99 tick < 33 ms "
                    "(retina perceivers; counts %s)" % ", ".join(
                        str(int(r["raw"]["agents"])) for r in retina),
                    "ours": max(fits) if fits else 0, "peer": None, "ratio": None})
    # The design budget: 1,000 perceiving agents within a 30 Hz frame, with a world's
    # saccades_per_tick bounding the worst ticks (BM_TickRetinaBudget/AGENTS/SACCADES).
    for r in find(table, r"^BM_TickRetinaBudget/1000/"):
        if "p99_ms" not in r["counters"]:
            continue
        out.append({"what": "runtime: p99 tick of 1,000 retina agents with %s saccades a tick "
                    "(ms; a 30 Hz frame is 33.3)" % r["name"].split("/")[2],
                    "ours": r["counters"]["p99_ms"], "peer": None, "ratio": None})
    return out


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    results = [json.load(open(p)) for p in sys.argv[2:]]
    table = rows(results)
    header = ("benchmark", "label", "real time", "cpu time", "throughput", "other counters")
    lines = []
    for r in table:
        other = ", ".join("%s %s" % (k, fmt(v)) for k, v in sorted(r["counters"].items()))
        cpu = r["raw"]["cpu_time"] * TO_SECONDS[r["raw"]["time_unit"]]
        lines.append((r["name"], r["label"][:44], "skipped" if r["error"] else
                      show_time(r["seconds"]), show_time(cpu), r["throughput"],
                      r["error"] or other))
    widths = [max(len(h), *(len(l[i]) for l in lines)) if lines else len(h)
              for i, h in enumerate(header[:-1])]
    print("  ".join(h.ljust(w) for h, w in zip(header, widths)) + "  " + header[-1])
    for l in lines:
        print("  ".join(c.ljust(w) for c, w in zip(l, widths)) + "  " + l[-1])
    comps = comparisons(table)
    if comps:
        print("\ncomparisons (same run):")
        for c in comps:
            if c["ratio"] is None:
                print("  %s: %s" % (c["what"], fmt(c["ours"])))
            else:
                print("  %s: %s vs %s, ratio %.3g" % (c["what"], fmt(c["ours"]), fmt(c["peer"]),
                                                      c["ratio"]))
    context = results[0]["context"] if results else {}
    with open(sys.argv[1], "w") as f:
        json.dump({"context": context, "benchmarks": [{k: v for k, v in r.items()}
                                                      for r in table],
                   "comparisons": comps}, f, indent=1)


if __name__ == "__main__":
    main()
