"""The Python dataclasses' defaults are the format library's: an item written with only
its required members reads back equal to the dataclass built with only those fields."""
import somod


def read_one(members):
    base = {"format": "somod-object", "version": 2,
            "description": {"name": "T", "class": "t"},
            "parts": [{"name": "body", "geometry": {"primitive": "box", "size": [1, 1, 1]}}]}
    base.update(members)
    import json
    result = somod.read_object_text(json.dumps(base))
    assert result.value is not None, result.diagnostics
    return result.value


def test_object_defaults():
    obj = read_one({
        "actions": [{"name": "a", "part": "body", "axis": [0, 0, 1], "range": [0, 0]}],
        "commands": [{"name": "c", "parameters": [{"name": "p", "range": [0, 0]}],
                      "moves": [{"action": "a", "to": 0.0}]}],
        "positions": [{"name": "p"}],
        "gestures": [{"name": "g", "posture": "open", "part": "body"}],
        "variables": [{"name": "v", "type": "bool", "initial": False}],
        "behaviours": [{"name": "b"}],
    })
    assert obj.description == somod.Description(name="T", class_name="t")
    assert obj.parts[0] == somod.Part(name="body", geometry=somod.Geometry.box((1, 1, 1)))
    assert obj.actions[0] == somod.Action(name="a", part="body")
    assert obj.commands[0] == somod.Command(
        name="c", parameters=[somod.CommandParameter(name="p")],
        moves=[somod.CommandMove(action="a", to=0.0)])
    assert obj.positions[0] == somod.Position(name="p")
    assert obj.gestures[0] == somod.Gesture(name="g", posture="open", part="body")
    assert obj.variables[0] == somod.Variable(name="v")
    assert obj.behaviours[0] == somod.Behaviour(name="b")


def test_world_defaults():
    result = somod.read_world_text(
        '{"format": "somod-world", "version": 1, "lights": [{"position": [0, 0, 3]}],'
        ' "places": [{"name": "p", "position": [0, 0, 0]}],'
        ' "objects": [{"name": "o", "file": "o.smobj"}],'
        ' "agents": [{"name": "a", "body": "humanoid"}]}')
    world = result.value
    assert world is not None, result.diagnostics
    assert world == somod.World(lights=[somod.Light()], places=[somod.Place(name="p")],
                                objects=[somod.ObjectInstance(name="o", file="o.smobj")],
                                agents=[somod.Agent(name="a")])
