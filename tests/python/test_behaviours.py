"""The behaviour language from Python: print, parse, build trees by hand."""
import pytest

import somod
from somod import Condition, Instruction


def test_print_and_parse_every_sample_behaviour(objects):
    for path in sorted(objects.glob("*.smobj")):
        for behaviour in somod.load_object(path).behaviours:
            text = somod.print_behaviour(behaviour)
            assert text.startswith("behaviour %s" % behaviour.name) and text.endswith("end\n")
            assert somod.parse_behaviours(text) == [behaviour], path


def test_build_a_tree_by_hand():
    guard = Condition.all_of(Condition.compare("state", "==", "closed"),
                             Condition.negate(Condition.compare("locked", "==", True)))
    assert somod.print_condition(guard) == "state == closed and not locked == true"
    assert somod.parse_condition("state == closed and not locked == true") == guard
    play = Instruction(op="play", target="go_to", arguments=[somod.Argument("height", 1.5)],
                       wait=False, comment="ride up")
    assert somod.print_instruction(play) == "play go_to(height=1.5) nowait  # ride up"
    lines = somod.print_instructions([play, Instruction(op="join")], indent=2)
    assert lines == "  play go_to(height=1.5) nowait  # ride up\n  join\n"
    assert somod.parse_instructions(lines) == [play, Instruction(op="join")]


def test_syntax_errors_say_where():
    with pytest.raises(somod.Error) as caught:
        somod.parse_behaviours("behaviour b\n  goto\nend\n", file="b.txt")
    d = caught.value.errors[0]
    assert d.file == "b.txt" and d.line == 2 and d.column > 0
    assert "b.txt:2:" in str(caught.value)
    with pytest.raises(somod.Error):
        somod.parse_condition("state ==")


def test_trees_with_wrong_values_are_refused():
    with pytest.raises(ValueError, match="instruction.op: 'fly' is not an instruction"):
        somod.print_instruction(Instruction(op="fly"))
    with pytest.raises(ValueError, match="hand: 'middle'"):
        somod.print_instruction(Instruction(op="rest", hand="middle"))
    with pytest.raises(TypeError, match=r"condition.value: expected a bool, int, float or str"):
        somod.print_condition(Condition(variable="x", value=[1]))
    with pytest.raises(ValueError, match="'=>' is not a comparison"):
        somod.print_condition(Condition(variable="x", op="=>", value=1))


def test_conditions_nested_too_deep_are_refused():
    deep = Condition.compare("x", "==", 1)
    for _ in range(100000):  # built without recursion; converting it must not recurse away
        deep = Condition.negate(deep)
    with pytest.raises(ValueError, match="nest at most 32 levels"):
        somod.print_condition(deep)
