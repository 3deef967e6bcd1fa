"""Bad input from Python: missing and corrupt files, worlds with errors, wrong types in
definitions. Each gives somod.Error (or TypeError, ValueError, KeyError for misuse) with a
message that says what and where; none crashes."""
import pytest

import somod


def test_missing_file(tmp_path):
    result = somod.read_object(tmp_path / "nope.smobj")
    assert not result.ok and result.value is None
    assert result.diagnostics[0].code == "unreadable"
    with pytest.raises(somod.Error, match="nope.smobj"):
        somod.load_object(tmp_path / "nope.smobj")
    with pytest.raises(somod.Error, match="nope.world.json"):
        somod.Run(tmp_path / "nope.world.json")


def test_corrupt_files(tmp_path):
    bad = tmp_path / "bad.smobj"
    bad.write_bytes(b'{"format": "somod-object", "version": 2,\n "parts": [1,,]}')
    with pytest.raises(somod.Error) as caught:
        somod.load_object(bad)
    d = caught.value.errors[0]
    assert d.code == "syntax" and d.line == 2 and d.file == str(bad)
    bad.write_bytes(b"\xff\xfe\x00garbage")
    assert not somod.read_object(bad).ok
    future = somod.read_object_text('{"format": "somod-object", "version": 99}')
    assert future.value is None and future.diagnostics[0].code == "newer-version"


def test_an_object_that_reads_but_does_not_validate(objects):
    text = (objects / "box.smobj").read_text().replace('"position": "front"', '"position": "frunt"')
    obj = somod.read_object_text(text, "box.smobj").value
    errors = [d for d in somod.validate_object(obj) if d.is_error]
    assert len(errors) == 1
    assert errors[0].code == "unknown-reference" and "front" in errors[0].suggestion
    assert errors[0].line > 0  # the source text came along with the Python object


def test_a_world_with_errors_does_not_run(samples, tmp_path):
    world = somod.load_world(samples / "worlds" / "grasp.world.json")
    world.objects[1].file = "../objects/ghost.smobj"
    with pytest.raises(somod.Error, match="ghost.smobj") as caught:
        somod.Run(world)
    assert caught.value.errors
    with pytest.raises(somod.Error, match="'sonar' is not in this build"):
        somod.Run(samples / "worlds" / "grasp.world.json", perceiver="sonar")


def test_wrong_types_name_the_field(objects, tmp_path):
    box = somod.load_object(objects / "box.smobj")
    box.parts[0].mass = "heavy"
    with pytest.raises(TypeError, match=r"object.parts\[0\].mass: expected a number, got str"):
        somod.write_object(box)
    box.parts[0].mass = 0.4
    box.positions[0].approach = (1, 0)
    with pytest.raises(TypeError, match=r"positions\[0\].approach: expected 3 numbers"):
        somod.validate_object(box)
    box.positions[0].approach = (1, 0, 0)
    box.extra = {"x-nan": float("nan")}
    with pytest.raises(ValueError, match="extra"):
        somod.write_object(box)
    box.extra = {}
    box.gestures = None
    with pytest.raises(TypeError, match="gestures: expected a list"):
        somod.save_object(box, tmp_path / "box.smobj")
    assert not (tmp_path / "box.smobj").exists()
    with pytest.raises(TypeError, match="has no field 'description'"):
        somod.write_object(object())


def test_saving_where_it_cannot(objects, tmp_path):
    box = somod.load_object(objects / "box.smobj")
    with pytest.raises(somod.Error, match="no/such/dir"):
        somod.save_object(box, tmp_path / "no" / "such" / "dir" / "box.smobj")


def test_run_misuse(samples):
    run = somod.Run(samples / "worlds" / "grasp.world.json")
    with pytest.raises(KeyError, match="no agent named 'bob'"):
        run.agent("bob")
    with pytest.raises(IndexError, match="agent index 5 is out of range"):
        run.agent(5)
    with pytest.raises(ValueError, match="ticks must be at least 1"):
        run.step(0)


@pytest.mark.parametrize("change, pointer", [
    (lambda w: setattr(w, "ambient", 1.5), "/ambient"),
    (lambda w: setattr(w.lights[0], "color", (1.0, 2.0, 0.0)), "/lights/0/color"),
    (lambda w: setattr(w.lights[0], "intensity", -1.0), "/lights/0/intensity"),
    (lambda w: setattr(w, "time_step", 2.0), "/time_step"),
    (lambda w: setattr(w.agents[0].perception, "width", 5000), "/agents/0/perception/width"),
    (lambda w: setattr(w, "saccades_per_tick", -1), "/saccades_per_tick"),
    (lambda w: setattr(w.agents[0].perception, "memory", 0.0), "/agents/0/perception/memory"),
    (lambda w: setattr(w.agents[0].perception, "refresh", -1.0), "/agents/0/perception/refresh"),
    (lambda w: setattr(w.agents[0].perception, "saccade_interval", 61.0),
     "/agents/0/perception/saccade_interval"),
])
def test_world_values_outside_their_documented_ranges(samples, change, pointer):
    world = somod.load_world(samples / "worlds" / "grasp.world.json")
    change(world)
    with pytest.raises(somod.Error) as caught:
        somod.compile_world(world)
    assert [d.pointer for d in caught.value.errors] == [pointer]
    assert caught.value.errors[0].code == "out-of-range"
