"""Objects from Python: load every sample, read and change every feature class, save,
and round trips that keep the bytes."""
import pathlib

import pytest

import somod


def test_every_sample_loads_validates_and_round_trips(objects, tmp_path):
    paths = sorted(objects.glob("*.smobj"))
    assert len(paths) >= 10
    for path in paths:
        obj = somod.load_object(path)
        assert obj.path == str(path)
        assert [d for d in somod.validate_object(obj) if d.is_error] == []
        text = somod.write_object(obj)
        assert text == path.read_text(encoding="utf-8"), path
        again = somod.read_object_text(text, path)
        assert again.ok and again.value == obj


def test_every_feature_class_reads(objects):
    door = somod.load_object(objects / "door.smobj")
    assert door.description.class_name == "door"
    assert "articulated" in door.description.tags
    assert [p.name for p in door.parts] == ["frame", "leaf", "handle"]
    leaf = door.part("leaf")
    assert leaf.geometry.kind == "mesh" and leaf.geometry.mesh == "../meshes/door.obj"
    swing = door.action("swing")
    assert swing.type == "rotation" and swing.part == "leaf"
    assert swing.max == pytest.approx(1.570796, abs=1e-3)
    ajar = door.command("ajar")
    assert ajar.moves[0].action == "swing" and ajar.moves[0].speed == 0.5
    assert door.position("front").capacity >= 1
    assert door.gesture("grasp_handle").part == "handle"
    state = door.variable("state")
    assert state.type == "enum" and state.values == ["closed", "open"] and state.initial == "closed"
    opening = door.behaviour("open")
    assert opening.precondition.kind == "all"
    assert [i.op for i in opening.instructions][:3] == ["goto", "look", "gesture"]
    assert opening.instructions[0].agent_side and not opening.instructions[-1].agent_side

    lift = somod.load_object(objects / "lift.smobj")
    go_to = lift.command("go_to")
    assert go_to.parameters[0].name == "height" and go_to.parameters[0].max == 3.0
    assert go_to.moves[0].to is None and go_to.moves[0].to_parameter == "height"
    with pytest.raises(KeyError, match="no command named 'fly'"):
        lift.command("fly")


def test_build_an_object_in_python_and_save_it(tmp_path):
    obj = somod.SmartObject(
        description=somod.Description(name="Mug", class_name="mug", tags=["kitchen"]),
        parts=[somod.Part(name="body", geometry=somod.Geometry.cylinder(0.04, 0.1), mass=0.3,
                          transform=somod.Transform(translation=(0, 0, 0.05)))],
        positions=[somod.Position(name="front", transform=somod.Transform((-0.5, 0, 0)))],
        gestures=[somod.Gesture(name="grasp", hand="right", posture="power_cylinder",
                                part="body", site=(-0.04, 0, 0), approach=(1, 0, 0))],
        variables=[somod.Variable(name="held", type="bool", initial=False)],
        behaviours=somod.parse_behaviours(
            "behaviour grasp when held == false\n  goto front\n  gesture grasp\n"
            "  attach body\n  set held = true\nend\n"),
    )
    assert [d for d in somod.validate_object(obj) if d.is_error] == []
    path = tmp_path / "mug.smobj"
    somod.save_object(obj, path)
    again = somod.load_object(path)
    assert again == obj
    assert somod.write_object(again) == path.read_text()


def test_changes_are_kept(objects, tmp_path):
    box = somod.load_object(objects / "box.smobj")
    box.position("front").capacity = 2
    box.parts[0].material.color = (1.0, 0.0, 0.0)
    box.description.tags.append("red")
    box.behaviours[0].instructions.insert(0, somod.Instruction(op="wait", seconds=0.5))
    box.extra["x-tool"] = {"made_by": "test"}
    path = tmp_path / "box.smobj"
    somod.save_object(box, path)
    again = somod.load_object(path)
    assert again.position("front").capacity == 2
    assert again.parts[0].material.color == (1.0, 0.0, 0.0)
    assert again.description.tags[-1] == "red"
    assert somod.print_instruction(again.behaviours[0].instructions[0]) == "wait 0.5"
    assert again.extra == {"x-tool": {"made_by": "test"}}


def test_every_feature_class_changes(objects, tmp_path):
    door = somod.load_object(objects / "door.smobj")
    door.description.purpose = "a test door"
    door.action("swing").speed = 2.5
    door.command("open").moves[0].to = 1.2
    door.command("open").parameters.append(somod.CommandParameter(name="unused", max=1.0))
    door.gesture("grasp_handle").hand = "left"
    door.gesture("grasp_handle").posture = ""
    door.gesture("grasp_handle").posture_joints = [0.1] * 16
    door.variable("locked").initial = True
    door.parts.append(somod.Part(name="sign", parent="leaf", geometry=somod.Geometry.box((0.2, 0.01, 0.1))))
    path = tmp_path / "door.smobj"
    somod.save_object(door, path)
    again = somod.load_object(path)
    assert again == door
    assert again.action("swing").speed == 2.5
    assert again.command("open").moves[0].to == 1.2
    assert again.gesture("grasp_handle").posture_joints == [0.1] * 16
    assert again.variable("locked").initial is True
    assert again.part("sign").parent == "leaf"
    warnings = {d.code for d in somod.validate_object(again) if not d.is_error}
    assert "unused" in warnings  # the parameter no move uses


def test_unknown_members_survive(objects):
    text = (objects / "box.smobj").read_text().replace(
        '"mass": 0.4,', '"mass": 0.4,\n      "x-vendor": [1, 2, {"a": null}],')
    result = somod.read_object_text(text, "box.smobj")
    assert result.ok
    assert result.value.parts[0].extra == {"x-vendor": [1, 2, {"a": None}]}
    again = somod.read_object_text(somod.write_object(result.value))
    assert again.value.parts[0].extra == {"x-vendor": [1, 2, {"a": None}]}


def test_migrates_version_1():
    goldens = pathlib.Path(__file__).resolve().parents[1] / "formats" / "migrate"
    for old in sorted(goldens.glob("*.v1.smobj")):
        result = somod.read_object(old)
        assert result.ok, result.diagnostics
        assert result.file_version == 1 and result.value.version == 2
        expected = old.with_name(old.name.replace(".v1.", ".expected."))
        assert somod.write_object(result.value) == expected.read_text(encoding="utf-8")


def test_posture_library_and_resources():
    names = somod.posture_names()
    assert "power_sphere" in names and len(names) >= 11
    assert (pathlib.Path(somod.resource_dir()) / "schema" / "smobj.schema.json").is_file()
