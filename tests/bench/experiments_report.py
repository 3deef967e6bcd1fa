#!/usr/bin/env python3
"""Helpers of scripts/experiments.

  experiments_report.py crowd3 WORLD OUT       the world with three agents on its mission
  experiments_report.py frames LOG DIR EVERY BEHAVIOUR...
                                               the frame (of DIR, one every EVERY s) when
                                               each behaviour of the run's LOG finished
  experiments_report.py look SOMOD WORLD TRACE CLASS PNG
                                               the picture of a tick of the run's TRACE when
                                               the agent attends an object of CLASS within
                                               2 m (somod perceive's log on stdout)
  experiments_report.py report DIR IMAGES PLOT the tables (markdown, stdout) and the plots
"""
import glob
import json
import math
import os
import re
import subprocess
import sys


def absolute(world_file):
    """The world with every relative path made absolute, so that it can live elsewhere."""
    w = json.load(open(world_file))
    base = os.path.dirname(os.path.abspath(world_file))
    for o in w["objects"]:
        o["file"] = os.path.normpath(os.path.join(base, o["file"]))
    for a in w["agents"]:
        if a.get("mission"):
            a["mission"] = os.path.normpath(os.path.join(base, a["mission"]))
        if a.get("perception", {}).get("model"):
            a["perception"]["model"] = os.path.normpath(os.path.join(base, a["perception"]["model"]))
    return w


def crowd3(world_file, out):
    """Two more agents on the first one's mission, 0.8 m and 1.6 m behind it (metres)."""
    w = absolute(world_file)
    first = w["agents"][0]
    x, y, _ = first["pose"]["translation"]
    for k, name in ((1, "bob"), (2, "cy")):
        a = json.loads(json.dumps(first))
        a["name"] = name
        a["pose"]["translation"] = [x + 0.8 * k * 0.6, y - 0.8 * k * 0.8, 0.0]
        w["agents"].append(a)
    json.dump(w, open(out, "w"), indent=1)


EVENT = re.compile(r"^\s*([\d.]+) s\s+(\S+)\s+(.*)$")


def waits(log):
    """Per agent: seconds from the first refused claim to the claim granted, and when its
    mission ended (from `somod run` event lines)."""
    agents = {}
    for line in open(log):
        m = EVENT.match(line)
        if not m:
            continue
        t, agent, what = float(m.group(1)), m.group(2), m.group(3)
        a = agents.setdefault(agent, {"refused_at": None, "waited": 0.0, "ended": None,
                                      "outcome": "unfinished"})
        if what.startswith("claim refused") and a["refused_at"] is None:
            a["refused_at"] = t
        elif what.startswith("using ") and a["refused_at"] is not None:
            a["waited"] += t - a["refused_at"]
            a["refused_at"] = None
        elif what.startswith("mission ") and (what.endswith("completed") or "failed" in what):
            a["ended"] = t
            a["outcome"] = "completed" if what.endswith("completed") else "failed"
    summary = next((l.strip() for l in open(log) if l.startswith("summary:")), "")
    return agents, summary


def frames(log, folder, every, behaviours):
    finished = {}
    for line in open(log):
        m = EVENT.match(line)
        if m and m.group(3).endswith(" finished"):
            finished.setdefault(m.group(3)[:-len(" finished")], float(m.group(1)))
    for b in behaviours:
        if b not in finished:
            sys.exit("%s: %s never finished" % (log, b))
        print(os.path.join(folder, "frame_%05d.png" % math.ceil(finished[b] / every)))


def look(somod, world, trace, cls, png):
    """`somod perceive` at the first tick, among those where the run's first agent perceives
    an object of class `cls` within 2 m (metres), whose look attends that object: a picture
    of the eyes on it whatever the run's timing."""
    candidates = []
    for line in open(trace):
        d = json.loads(line)
        if "agent" not in d or "pose" not in d:
            continue
        x, y = d["pose"][0], d["pose"][1]
        for p in d.get("perceived", []):
            q = p["position"]
            if p["class"] == cls and math.hypot(q[0] - x, q[1] - y) < 2.0:
                candidates.append(d["tick"])
                break
    for tick in candidates[:400]:  # a few hundred runs of under a second
        out = subprocess.run([somod, "perceive", world, "--tick", str(tick), "--png", png],
                             capture_output=True, text=True, check=True).stdout
        if "attended: " + cls in out:
            sys.stdout.write("$ %s perceive %s --tick %d --png %s\n%s" % (somod, world, tick, png,
                                                                          out))
            return
    sys.exit("no tick of %s attends a %s within 2 m" % (trace, cls))


def accuracy(d, axis):
    """{classifier: [(x, accuracy)]} from the train/AXIS-CLASSIFIER-X.json files."""
    out = {}
    for f in sorted(glob.glob(os.path.join(d, "train", axis + "-*.json"))):
        _, classifier, x = os.path.basename(f)[:-5].split("-", 2)
        try:
            j = json.load(open(f))
        except ValueError:
            continue
        out.setdefault(classifier, []).append((float(x), j["accuracy"], j["train_seconds"]))
    return {k: sorted(v) for k, v in out.items()}


def plot(plot_tool, images, name, title, x_label, series, log_x):
    spec = {"title": title, "x_label": x_label, "y_label": "held-out accuracy",
            "y_range": [0, 1], "log_x": log_x, "series": series}
    spec_file = os.path.join(images, name + ".json")
    json.dump(spec, open(spec_file, "w"))
    subprocess.check_call([plot_tool, "lines", spec_file, os.path.join(images, name + ".png")])
    os.remove(spec_file)


def report(d, images, plot_tool):
    p = print
    m = json.load(open(os.path.join(d, "measures.json")))
    p("# Experiment figures\n")
    p("Commands: `%s/commands.txt`.\n" % d)
    p("## Placements (section 7 grasp, Figure 11 chair)\n")
    p("| world | perceiver | placements | completed | mean simulated s | misclassified | "
      "not found | unreachable | grasp missed | timed out | wrong object | "
      "looks misclassified / unknown / all |")
    p("|---|---|---|---|---|---|---|---|---|---|---|---|")
    # measures-clutter-N.json and measures-unknown-clutter-N.json (when there): the grasp
    # world with N boxes and prisms, or N bottles and mugs, added.
    rows = [(m, key, "") for key in ("grasp_retina", "grasp_oracle", "chair_retina",
                                     "chair_oracle")]
    for n in (2, 4):
        for stem, kind in (("clutter", "known"), ("unknown-clutter", "unknown")):
            f = os.path.join(d, "measures-%s-%d.json" % (stem, n))
            if os.path.exists(f):
                mc = json.load(open(f))
                rows += [(mc, key, ", %d pieces of %s clutter" % (n, kind))
                         for key in ("grasp_retina", "grasp_oracle")]
    f = os.path.join(d, "measures-occluded.json")  # each target set back behind a box
    if os.path.exists(f):
        mo = json.load(open(f))
        rows += [(mo, key, ", a box before each target") for key in ("grasp_retina",
                                                                    "grasp_oracle")]
    for ms, key, clutter in rows:
        if key not in ms:
            continue
        r, c = ms[key], ms[key]["causes"]
        p("| %s%s | %s | %d | %d (%.0f%%) | %.1f | %d | %d | %d | %d | %d | %d | %d / %d / %d |"
          % (r["world"], clutter, r["perceiver"], r["placements"], r["completed"],
             100 * r["rate"], r["mean_seconds"], c["misclassified"], c["not found"],
             c["unreachable"], c["grasp missed"], c["timed out"], c["wrong object"],
             r["misclassified_looks"], r["unknown_looks"], r["looks"]))
        for f in r["failed"]:
            p("\n- %s %s seed %d: %s (%s)" % (r["world"], r["perceiver"], f["seed"], f["cause"],
                                              f["failure"]))
    p("\n## Part detection (section 6.2)\n")
    p("| target | looks (streams) | attended | found as the part | part in the line of sight "
      "| of those, found | whole/part flag right | position error median / p95 (m) | "
      "classes given |")
    p("|---|---|---|---|---|---|---|---|---|")
    # measures.json: the looks every setting was tried on; measures-other-looks.json (when
    # there): the same measure on looks from other random streams (--seed).
    sets = [(m, "default")]
    other = os.path.join(d, "measures-other-looks.json")
    if os.path.exists(other):
        sets.append((json.load(open(other)), "other"))
    for ms, streams in sets:
        for key in ("door_handle", "chair_legs"):
            if key in ms:
                r = ms[key]
                p("| %s | %d (%s) | %d | %d (%.1f%%) | %d | %d (%.1f%%) | %.1f%% of %d | "
                  "%.3f / %.3f | %s |" % (
                      key, r["looks"], streams, r["attended"], r["detected_as_part"],
                      100 * r["rate"], r["in_view"], r["in_view_detected_as_part"],
                      100 * r["rate_in_view"], 100 * r["flag_accuracy"], r["found_instance"],
                      r["position_error_median_m"], r["position_error_p95_m"],
                      json.dumps(r["classes"])))
    for ms, streams in sets:
        if "position" in ms:
            r = ms["position"]
            p("\nStereo position, 0.6-3 m (%s streams): %d of %d located, error/range median "
              "%.2f%%, p95 %.2f%%, %.1f%% within 5%%." % (
                  streams, r["located"], r["looks"], 100 * r["median"], 100 * r["p95"],
                  100 * r["within_5_percent"]))
        if "tracked" in ms:
            r = ms["tracked"]
            for when, says in (("first_look", "at the first look"),
                               ("tracked", "after %d ticks of watching" % r["ticks"])):
                w = r[when]
                p("\nThe memory's place of an object %s (%s streams): %d of %d located, "
                  "error/range median %.2f%%, p95 %.2f%%; on the floor median %.2f%%, p95 %.2f%%." % (
                      says, streams, w["located"], r["looks"], 100 * w["median"], 100 * w["p95"],
                      100 * w["floor_median"], 100 * w["floor_p95"]))
    for axis, x_label, log_x in (("noise", "retina noise sigma (128 px)", False),
                                 ("width", "retina width, px (noise 0.02)", True),
                                 ("views", "views per class (not stretched, noise 0.02)", True)):
        acc = accuracy(d, axis)
        if not acc:
            continue
        xs = sorted({x for v in acc.values() for x, _, _ in v})
        p("\n## Accuracy against %s\n" % x_label)
        p("| classifier | " + " | ".join("%g" % x for x in xs) + " |")
        p("|---|" + "---|" * len(xs))
        for k, v in sorted(acc.items()):
            by = {x: (a, s) for x, a, s in v}
            p("| %s | " % k.replace("_", " ") + " | ".join("%.1f%% (%.1f s)" % (100 * by[x][0], by[x][1])
                                         if x in by else "" for x in xs) + " |")
        p("| oracle | " + " | ".join("100%" for _ in xs) + " |")
        series = [{"name": k.replace("_", " "), "x": [x for x, _, _ in v], "y": [a for _, a, _ in v]}
                  for k, v in sorted(acc.items())]
        series.append({"name": "oracle", "x": xs, "y": [1.0] * len(xs), "dashed": True})
        plot(plot_tool, images, "experiments-accuracy-" + axis,
             "five primitives, held-out views: accuracy against " + axis, x_label, series, log_x)
    p("\n## Three agents sharing an object\n")
    p("| world | agent | outcome | mission ended (s) | waited for a claim (s) |")
    p("|---|---|---|---|---|")
    for world in ("lift", "door3"):
        log = os.path.join(d, world + ".log")
        if not os.path.exists(log):
            continue
        agents, summary = waits(log)
        for name, a in agents.items():
            p("| %s | %s | %s | %s | %.2f |" % (world, name, a["outcome"],
                                                "%.2f" % a["ended"] if a["ended"] else "-",
                                                a["waited"]))
        p("| %s | | %s | | |" % (world, summary))


def main():
    if len(sys.argv) >= 6 and sys.argv[1] == "frames":
        frames(sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5:])
    elif len(sys.argv) == 4 and sys.argv[1] == "crowd3":
        crowd3(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 7 and sys.argv[1] == "look":
        look(*sys.argv[2:7])
    elif len(sys.argv) == 5 and sys.argv[1] == "report":
        report(sys.argv[2], sys.argv[3], sys.argv[4])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
