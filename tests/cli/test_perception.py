"""somod train, somod perceive and somod run with retinas: what a user sees, and what bad
input gets."""
import json
import os
import re


def objects(samples, *names):
    return [os.path.join(samples, "objects", n + ".smobj") for n in names]


def world(samples, name):
    return os.path.join(samples, "worlds", name + ".world.json")


def test_train_reports_accuracy_and_writes_a_model_that_perceive_uses(somod, samples, tmp_path):
    model = tmp_path / "m.yml"
    r = somod("train", *objects(samples, "cone", "sphere", "box"), "--out", model, "--views", 40, "--seed", 2, "--json")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout.strip().splitlines()[-1])
    assert summary["classes"] == ["box", "cone", "sphere"]
    assert 0.0 <= summary["accuracy"] <= 1.0 and summary["test_views"] > 0
    assert len(summary["confusion"]) == 3 and all(len(row) == 4 for row in summary["confusion"])
    assert "confusion (rows: true class" in r.stdout
    assert "100%" in r.stderr  # the progress bar finished
    assert model.stat().st_size > 1000
    png = tmp_path / "view.png"
    r = somod("perceive", "--training", *objects(samples, "cone", "sphere", "box"), "--view", 1, "--model", model, "--png", png)
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_train_refuses_one_class_and_bad_objects(somod, samples, invalid, tmp_path):
    r = somod("train", *objects(samples, "cone"), "--out", tmp_path / "m.yml", "--views", 10)
    assert r.returncode == 1
    assert "needs at least two" in r.stderr
    r = somod("train", os.path.join(invalid, "misspelt_position.smobj"), "--out", tmp_path / "m.yml")
    assert r.returncode == 2
    assert "misspelt_position.smobj:112:23: error: unknown position 'frontt'" in r.stderr
    assert not (tmp_path / "m.yml").exists()


def refused(somod, samples, tmp_path, says, *options):
    """somod train on two objects with these options is refused: exit 2, `says` on stderr,
    and no model file written."""
    r = somod("train", *objects(samples, "cone", "sphere"), "--out", tmp_path / "m.yml", *options)
    assert r.returncode == 2, options
    assert says in r.stderr, r.stderr
    assert not (tmp_path / "m.yml").exists()


def test_train_takes_several_hidden_layers_and_refuses_too_many(somod, samples, tmp_path):
    model = tmp_path / "deep.yml"
    r = somod("train", *objects(samples, "cone", "sphere", "box"), "--out", model, "--views", 40, "--hidden", "20,10")
    assert r.returncode == 0, r.stderr
    assert "layer_sizes: [ 260, 20, 10, 3 ]" in model.read_text()
    refused(somod, samples, tmp_path, "--hidden: 5 hidden layers in one network (at most 4)", "--hidden", "9,8,7,6,5")
    for bad, says in (("20,1", "a hidden layer of 1 unit (each 2 to 1000)"),
                      ("20,,10", "expected units of each hidden layer, as 40 or 60,30, or of several networks, as 40/60,30; got '20,,10'"),
                      ("40/", "expected units of each hidden layer, as 40 or 60,30, or of several networks, as 40/60,30; got '40/'"),
                      ("/".join(["4"] * 9), "9 networks (at most 8)")):
        refused(somod, samples, tmp_path, "--hidden: " + says, "--hidden", bad)


def trained_and_used(somod, samples, tmp_path, name, *options):
    """Trains a small model with these options, checks a world's agent sees with it, and
    returns the model file's text."""
    model = tmp_path / name
    r = somod("train", *objects(samples, "cone", "sphere", "box"), "--out", model, "--views", 40, *options)
    assert r.returncode == 0, r.stderr
    r = somod("perceive", world(samples, "grasp"), "--tick", 590, "--model", model, "--png", tmp_path / "eyes.png")
    assert r.returncode == 0, r.stderr
    return model.read_text()


def test_train_makes_a_committee_of_networks_of_other_layers(somod, samples, tmp_path):
    text = trained_and_used(somod, samples, tmp_path, "mixed.yml", "--hidden", "20/12,6")
    assert "networks:" in text and "layer_sizes: [ 260, 20, 3 ]" in text and "layer_sizes: [ 260, 12, 6, 3 ]" in text
    assert "hidden layers 20/12,6" in text
    refused(somod, samples, tmp_path, "--committee 2 with 2 networks in --hidden 20/12,6: give one or the other",
            "--hidden", "20/12,6", "--committee", 2)


def test_train_makes_a_committee_of_mlps_and_refuses_too_large_a_one(somod, samples, tmp_path):
    text = trained_and_used(somod, samples, tmp_path, "committee.yml", "--committee", 2)
    assert "networks:" in text and text.count("layer_sizes: [ 260, 40, 3 ]") == 2
    assert "hidden layers 40, a committee of 2" in text
    refused(somod, samples, tmp_path, "--committee: expected networks from 1 to 8, got '9'", "--committee", 9)


def test_train_takes_the_foveal_views_size_and_refuses_a_malformed_one(somod, samples, tmp_path):
    text = trained_and_used(somod, samples, tmp_path, "small-fovea.yml", "--fovea", "16x24")
    assert "foveal_columns: 16" in text and "foveal_rows: 24" in text
    for bad, says in (("16", "expected COLUMNSxROWS, for example 24x32, got '16'"),
                      ("16x24x2", "expected COLUMNSxROWS, for example 24x32, got '16x24x2'"),
                      ("2x24", "each of columns and rows must be 4 to 256, got '2x24'"),
                      ("16x1000", "each of columns and rows must be 4 to 256, got '16x1000'")):
        refused(somod, samples, tmp_path, says, "--fovea", bad)


def test_train_takes_sizes_from_foveal_stereo_unless_told_the_overview(somod, samples, tmp_path):
    assert "foveal_stereo: 1" in trained_and_used(somod, samples, tmp_path, "stereo.yml")
    text = trained_and_used(somod, samples, tmp_path, "overview.yml", "--fovea-depth", "overview")
    assert "foveal_stereo: 0" in text and "; depth from the overview" in text
    # From tick 400 on, the first look that attends a region: the sphere, 0.97 m away.
    said = {}
    for name in ("stereo.yml", "overview.yml"):
        r = somod("perceive", world(samples, "grasp"), "--tick", 400, "--until-attended", "--model", tmp_path / name, "--png", tmp_path / "eyes.png")
        assert r.returncode == 0, r.stderr
        assert "attended: " in r.stdout, r.stdout
        said[name] = r.stdout
    assert re.search(r"sizes at \d\.\d\d m by foveal stereo", said["stereo.yml"]), said["stereo.yml"]
    assert re.search(r"1 rad, shape_profile, foveal stereo, \d+ region\(s\)", said["stereo.yml"]), said["stereo.yml"]
    assert "foveal stereo" not in said["overview.yml"]
    # A model from before foveal stereo (no such key) is still used, with the overview's depth.
    old = tmp_path / "old.yml"
    old.write_text(text.replace("   foveal_stereo: 0\n", ""))
    r = somod("perceive", world(samples, "grasp"), "--tick", 590, "--model", old, "--png", tmp_path / "old.png")
    assert r.returncode == 0, r.stderr
    refused(somod, samples, tmp_path, "--fovea-depth: both not in {stereo,overview}", "--fovea-depth", "both")


def test_train_strip_profile_classifies_from_the_strips_without_a_saccade(somod, samples, tmp_path):
    text = trained_and_used(somod, samples, tmp_path, "strips.yml", "--extractor", "strip_profile")
    assert "extractor: strip_profile" in text and "; no saccade" in text
    r = somod("perceive", world(samples, "grasp"), "--tick", 100, "--model", tmp_path / "strips.yml", "--png", tmp_path / "eyes.png")
    assert r.returncode == 0, r.stderr
    assert "1 rad, strip_profile, no saccade, " in r.stdout, r.stdout
    assert "foveal stereo" not in r.stdout
    # The foveal view's options mean nothing to it: refused, and nothing is written.
    for option in (["--fovea", "16x16"], ["--fovea-depth", "overview"]):
        refused(somod, samples, tmp_path,
                "--fovea and --fovea-depth set the foveal view, and 'strip_profile' reads the overview strips without a saccade",
                "--extractor", "strip_profile", *option)


def test_train_glimpse_profile_looks_through_its_own_small_fovea_unless_told_another(somod, samples, tmp_path):
    text = trained_and_used(somod, samples, tmp_path, "glimpse.yml", "--extractor", "glimpse_profile")
    assert "extractor: glimpse_profile" in text
    assert "foveal_columns: 16" in text and "foveal_rows: 16" in text and "foveal_stereo: 1" in text
    r = somod("perceive", world(samples, "grasp"), "--tick", 400, "--until-attended", "--model", tmp_path / "glimpse.yml", "--png", tmp_path / "eyes.png")
    assert r.returncode == 0, r.stderr
    assert re.search(r"1 rad, glimpse_profile, foveal stereo, \d+ region\(s\)", r.stdout), r.stdout
    text = trained_and_used(somod, samples, tmp_path, "glimpse-24.yml", "--extractor", "glimpse_profile", "--fovea", "24x32")
    assert "foveal_columns: 24" in text and "foveal_rows: 32" in text


def test_perceive_pictures_a_world_through_the_agents_eyes(somod, samples, tmp_path):
    png = tmp_path / "eyes.png"
    r = somod("perceive", world(samples, "grasp"), "--tick", 590, "--png", png)
    assert r.returncode == 0, r.stderr
    assert "ana at tick 590" in r.stdout and "1d 128 px" in r.stdout
    assert any(s in r.stdout for s in ("attended:", "no region attended", "nothing in view"))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def refused_past_the_missions_and_for_a_training_view(somod, samples, tmp_path, flag, says):
    """The grasp mission has ended by tick 1600 with nothing found: exit 1, said, and the
    last look still pictured; a training view is one look, so the flag is refused there."""
    late = tmp_path / "late.png"
    r = somod("perceive", world(samples, "grasp"), "--tick", 1600, flag, "--png", late)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "ana %s from tick 1600 to tick 1600 (its missions ended)" % says in r.stderr
    assert late.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    r = somod("perceive", "--training", os.path.join(samples, "objects", "cone.smobj"), flag,
              "--png", tmp_path / "t.png")
    assert r.returncode == 2 and flag + " goes on through a world's run; a training view is one look" in r.stderr
    assert not (tmp_path / "t.png").exists()


def test_perceive_goes_on_to_the_first_look_that_attends_a_region(somod, samples, tmp_path):
    png = tmp_path / "eyes.png"
    r = somod("perceive", world(samples, "grasp"), "--tick", 590, "--until-attended", "--png", png)
    assert r.returncode == 0, r.stderr
    tick = int(re.search(r"ana at tick (\d+)", r.stdout).group(1))
    assert tick >= 590
    assert "attended: " in r.stdout and "really there: " in r.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    refused_past_the_missions_and_for_a_training_view(somod, samples, tmp_path, "--until-attended",
                                                      "attended no region")


def test_perceive_goes_on_to_the_first_look_that_recognises_what_it_attends(somod, samples, tmp_path):
    png = tmp_path / "eyes.png"
    r = somod("perceive", world(samples, "grasp"), "--tick", 590, "--until-recognised", "--png", png)
    assert r.returncode == 0, r.stderr
    tick = int(re.search(r"ana at tick (\d+)", r.stdout).group(1))
    attended = re.search(r"attended: (\w+) \((\d+)%\)", r.stdout)
    assert tick >= 590 and attended, r.stdout
    assert attended.group(1) in ("cone", "cylinder", "sphere"), r.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # --until-attended stops at the first look attending anything, recognised or not: never
    # later than --until-recognised.
    r = somod("perceive", world(samples, "grasp"), "--tick", 590, "--until-attended", "--png", png)
    assert r.returncode == 0, r.stderr
    assert int(re.search(r"ana at tick (\d+)", r.stdout).group(1)) <= tick
    refused_past_the_missions_and_for_a_training_view(somod, samples, tmp_path, "--until-recognised",
                                                      "recognised nothing")


def test_a_damaged_model_is_refused_naming_the_file(somod, samples, tmp_path):
    bad = tmp_path / "bad.yml"
    bad.write_text("not a model at all\n")
    r = somod("perceive", world(samples, "grasp"), "--model", bad, "--png", tmp_path / "x.png")
    assert r.returncode == 2
    assert str(bad) + ": error: cannot read the model" in r.stderr


def test_a_model_for_another_retina_stops_the_run_before_it_starts(somod, samples, tmp_path):
    w = json.loads(open(world(samples, "grasp")).read())
    w["agents"][0]["perception"]["width"] = 64
    for o in w["objects"]:
        o["file"] = os.path.join(samples, "worlds", o["file"])
    w["agents"][0]["mission"] = os.path.join(samples, "worlds", w["agents"][0]["mission"])
    path = tmp_path / "narrow.world.json"
    path.write_text(json.dumps(w))
    r = somod("run", path)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "[/agents/0/perception/retina]" in r.stderr
    assert "trained for 1d 128 px" in r.stderr
    r = somod("run", path, "--perceiver", "oracle")
    assert r.returncode == 0, r.stderr


def test_retina_and_oracle_runs_both_complete_the_grasp_world(somod, samples):
    for perceiver in ("retina", "oracle"):
        r = somod("run", world(samples, "grasp"), "--perceiver", perceiver)
        assert r.returncode == 0, r.stdout + r.stderr
        for name in ("cone", "cylinder", "sphere"):
            assert "found %s (%s)" % (name, name) in r.stdout


def test_perceive_says_when_attention_passed_over_a_speck_of_noise(somod, samples, tmp_path):
    """A region two pixels wide no brighter than the noise, which no overview of the ticks
    before showed, is passed over (perception.md, "Specks of noise"), and the caption says so."""
    said = []
    for tick in range(100, 320, 20):
        r = somod("perceive", world(samples, "grasp"), "--tick", tick, "--png", tmp_path / "eyes.png")
        assert r.returncode == 0, r.stderr
        if "passed over" in r.stdout:
            said.append(r.stdout)
            assert re.search(r"passed over \d+ speck\(s\) of noise the ticks before did not show \(grey\)", r.stdout)
            assert int(re.search(r"(\d+) region\(s\)", r.stdout).group(1)) >= 1
    assert said, "some look of the grasp world's agent passes over a speck"
