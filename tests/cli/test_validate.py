"""somod validate: diagnostics, exit codes, machine output, many files."""
import glob
import json
import os
import shutil


def test_all_samples_are_valid(somod, samples):
    files = sorted(glob.glob(os.path.join(samples, "objects", "*.smobj")))
    files += sorted(glob.glob(os.path.join(samples, "missions", "*.mission")))
    files += sorted(glob.glob(os.path.join(samples, "worlds", "*.world.json")))
    r = somod("validate", *files)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert r.stdout.startswith("checked %d file(s): %d valid, 0 with errors" % (len(files), len(files)))


def test_misspelt_position_exits_1_with_location_and_suggestion(somod, invalid):
    r = somod("validate", "misspelt_position.smobj", cwd=invalid)
    assert r.returncode == 1
    assert ("misspelt_position.smobj:112:23: error: unknown position 'frontt' "
            "(did you mean 'front'?)") in r.stderr
    assert "1 with errors (1 error(s)" in r.stdout


def test_every_golden_invalid_file_fails(somod, invalid):
    files = sorted(glob.glob(os.path.join(invalid, "*.smobj")))
    r = somod("validate", "--no-files", *files)
    assert r.returncode == 1
    assert "0 valid, %d with errors" % len(files) in r.stdout


def test_json_output(somod, invalid, samples):
    r = somod("validate", "--format", "json", os.path.join(invalid, "misspelt_position.smobj"),
              os.path.join(samples, "objects", "cone.smobj"))
    assert r.returncode == 1
    report = json.loads(r.stdout)
    assert report["errors"] == 1
    first, second = report["files"]
    assert first["valid"] is False and second["valid"] is True
    d = first["diagnostics"][0]
    assert (d["line"], d["column"], d["pointer"]) == (112, 23, "/behaviours/0/instructions/0/position")
    assert d["suggestion"] == "did you mean 'front'?"


def test_unreadable_and_usage_exit_2(somod, samples):
    r = somod("validate", "/nonexistent/x.smobj", os.path.join(samples, "objects", "cone.smobj"))
    assert r.returncode == 2
    assert "/nonexistent/x.smobj: error: cannot open: No such file or directory" in r.stderr
    assert somod("validate").returncode == 2
    assert somod("validate", "--format", "xml", "a.smobj").returncode == 2
    assert somod("frobnicate").returncode == 2
    r = somod("validate", os.path.join(samples, "meshes", "door.obj"))
    assert r.returncode == 2
    assert "not a somod file" in r.stderr


def test_hundreds_of_files_in_one_call(somod, samples, tmp_path):
    cone = os.path.join(samples, "objects", "cone.smobj")
    files = []
    for i in range(300):
        path = tmp_path / ("cone%03d.smobj" % i)
        shutil.copy(cone, path)
        files.append(str(path))
    broken = tmp_path / "broken.smobj"
    broken.write_text("{\n  \"format\": \"somod-object\",\n")
    r = somod("validate", *files, str(broken))
    assert r.returncode == 1
    assert "checked 301 file(s): 300 valid, 1 with errors" in r.stdout
    assert str(broken) + ":3:1: error: invalid JSON" in r.stderr


def test_warnings_do_not_fail(somod, samples, tmp_path):
    text = open(os.path.join(samples, "objects", "cone.smobj")).read()
    path = tmp_path / "warn.smobj"
    path.write_text(text.replace('"capacity": 1', '"capacity": 1, "capacty": 2', 1))
    r = somod("validate", str(path))
    assert r.returncode == 0
    assert "warning: unknown field 'capacty' is kept as it is (did you mean 'capacity'?)" in r.stderr


def paced_world(samples, tmp_path, **pacing):
    """The grasp world in tmp_path (its files found through samples) with pacing set."""
    world = json.load(open(os.path.join(samples, "worlds", "grasp.world.json")))
    base = os.path.join(samples, "worlds")
    for o in world["objects"]:
        o["file"] = os.path.join(base, o["file"])
    agent = world["agents"][0]
    agent["mission"] = os.path.join(base, agent["mission"])
    agent["perception"].update(pacing)
    path = tmp_path / "paced.world.json"
    path.write_text(json.dumps(world, indent=2))
    return path


def test_perception_pacing_out_of_range_and_refresh_after_memory(somod, samples, tmp_path):
    r = somod("validate", paced_world(samples, tmp_path, saccade_interval=0.1, memory=4.0))
    assert r.returncode == 0 and r.stderr == "", r.stderr
    r = somod("validate", paced_world(samples, tmp_path, saccade_interval=-0.5))
    assert r.returncode == 1
    assert "error: 'saccade_interval' must be in [0, 60] seconds" in r.stderr
    assert "paced.world.json:" in r.stderr.split("error")[0]
    r = somod("validate", "--format", "json", paced_world(samples, tmp_path, refresh=3.0))
    assert r.returncode == 0, r.stdout
    d = json.loads(r.stdout)["files"][0]["diagnostics"]
    assert [(x["severity"], x["pointer"]) for x in d] == [("warning", "/agents/0/perception/refresh")]
    assert "is not shorter than 'memory' (2.5 s)" in d[0]["message"]
    assert d[0]["line"] > 0
