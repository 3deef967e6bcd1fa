"""somod run: sample worlds complete, traces are deterministic, frames are written, bad
worlds are refused with diagnostics and exit 2, failures exit 1."""
import glob
import json
import os


def world(samples, name):
    return os.path.join(samples, "worlds", name + ".world.json")


def bad(name):
    return os.path.join(os.environ["SOMOD_TESTS"], "runtime", "worlds", name + ".world.json")


def test_every_sample_world_completes(somod, samples):
    for path in sorted(glob.glob(os.path.join(samples, "worlds", "*.world.json"))):
        r = somod("run", path)
        assert r.returncode == 0, path + "\n" + r.stdout + r.stderr
        summary = r.stdout.strip().splitlines()[-1]
        assert " 0 failed, 0 unfinished" in summary, summary
        assert "mission" in r.stdout and "completed" in r.stdout


def test_events_read_as_a_story(somod, samples):
    r = somod("run", world(samples, "grasp"))
    lines = r.stdout.splitlines()
    assert any("ana  found cone (cone)" in l for l in lines)
    assert any("ana  using cone.grasp" in l for l in lines)
    assert any("ana  cone.grasp finished" in l for l in lines)
    assert any("ana  mission grasp_primitives completed" in l for l in lines)


def test_the_same_seed_gives_the_same_trace(somod, samples, tmp_path):
    a, b = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    assert somod("run", world(samples, "lift"), "--seed", "3", "--trace", a, "-q").returncode == 0
    assert somod("run", world(samples, "lift"), "--seed", "3", "--trace", b, "-q").returncode == 0
    assert a.read_bytes() == b.read_bytes()
    records = [json.loads(l) for l in a.read_text().splitlines()]
    agents = [r for r in records if "agent" in r and "pose" in r]
    assert {r["agent"] for r in agents} == {"ana", "bob", "cy"}
    assert any("interaction" in r and r["outcome"] == "completed" for r in records)
    assert any(r.get("object") == "lift" and r["actions"]["raise"] == 3.0 for r in records)


def test_a_trace_says_how_sure_each_percept_is_of_its_place(somod, samples, tmp_path):
    """Retina percepts carry their position's error and distance (docs/trace.md); the
    oracle's are exact."""
    for perceiver, exact in (("retina", False), ("oracle", True)):
        trace = tmp_path / (perceiver + ".jsonl")
        r = somod("run", world(samples, "grasp"), "--perceiver", perceiver, "--trace", trace, "-q")
        assert r.returncode == 0, r.stderr
        seen = [p for l in trace.read_text().splitlines() for p in json.loads(l).get("perceived", [])]
        assert seen, "something perceived"
        assert all(p["distance"] > 0 for p in seen)
        if exact:
            assert all(p["error"] == 0 for p in seen)
        else:
            assert all(0 < p["error"] < 1.0 for p in seen), max(p["error"] for p in seen)


def test_frames_are_pictures(somod, samples, tmp_path):
    r = somod("run", world(samples, "grasp"), "--frames", tmp_path / "frames", "--frame-every", "2", "-q")
    assert r.returncode == 0
    frames = sorted((tmp_path / "frames").glob("frame_*.png"))
    assert len(frames) >= 10
    assert frames[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "frame(s) in" in r.stdout


def test_bad_worlds_exit_2_with_diagnostics(somod):
    cases = {
        "missing_object": "missing_object.world.json:22:15: error: object file '../../../samples/objects/cnoe.smobj' does not exist",
        "unknown_behaviour": "unknown_behaviour.mission:6:3: error: objects of class 'cone' have no behaviour 'grsp' (did you mean 'grasp'?)",
        "unreachable_position": "error: position 'front' of cone is inside counter.top: no agent can stand there",
    }
    for name, message in cases.items():
        r = somod("run", bad(name))
        assert r.returncode == 2, name
        assert message in r.stderr, r.stderr
        assert "cannot run the world" in r.stderr


def test_usage_errors_exit_2(somod, samples, tmp_path):
    assert somod("run").returncode == 2
    assert somod("run", tmp_path / "none.world.json").returncode == 2
    assert somod("run", world(samples, "grasp"), "--seconds", "-1").returncode == 2
    assert somod("run", world(samples, "grasp"), "--trace", tmp_path / "no" / "dir" / "t.jsonl").returncode == 2


def test_out_of_range_numbers_say_what_was_expected_in_what_unit(somod, samples, tmp_path):
    grasp = world(samples, "grasp")
    cases = [
        (("run", grasp, "--ticks", "0"), "--ticks: expected ticks 1 or more, got '0'"),
        (("run", grasp, "--seconds", "inf"), "--seconds: expected seconds above 0, got 'inf'"),
        (("run", grasp, "--frame-every", "soon"), "--frame-every: expected seconds above 0, got 'soon'"),
        (("perceive", grasp, "--agent", "ana", "--tick", "-3", "--png", tmp_path / "eyes.png"),
         "--tick: expected ticks 0 or more, got '-3'"),
        (("train", os.path.join(samples, "objects", "cone.smobj"), "--out", tmp_path / "m.yml", "--fov", "9"),
         "--fov: expected radians from 0.1 to 3, got '9'"),
        (("serve", grasp, "--max-frame", "10"), "--max-frame: expected bytes from 1024 to 1073741824, got '10'"),
    ]
    for args, says in cases:
        r = somod(*args)
        assert r.returncode == 2, args
        assert says in r.stderr, r.stderr
        assert "17976931348623157" not in r.stderr  # no bound printed as a 300-digit double
    assert not (tmp_path / "eyes.png").exists() and not (tmp_path / "m.yml").exists()


def test_failures_and_time_limits_exit_1(somod, samples):
    r = somod("run", bad("walled_in"))
    assert r.returncode == 1
    assert "there is no way around the objects between them" in r.stdout
    r = somod("run", world(samples, "lift"), "--ticks", "10")
    assert r.returncode == 1
    assert "unfinished at the time limit" in r.stdout
