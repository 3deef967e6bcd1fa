"""somod: smart objects (the paper's eight interaction feature classes), their behaviour
language, worlds, and headless runs of perception-guided agents, from Python.

Load, change and save objects::

    import somod
    door = somod.load_object("samples/objects/door.smobj")
    door.position("front").capacity = 2
    print(somod.print_behaviour(door.behaviour("open")))
    problems = [d for d in somod.validate_object(door) if d.is_error]
    somod.save_object(door, "door.smobj")

Run a world and read its state::

    run = somod.Run("samples/worlds/grasp.world.json")
    for event in run.run_to_end():
        print(event.time, event.agent, event.message)
    print(run.agent("ana").mission_status, run.instance("cone").variables)

Definitions are plain dataclasses (:mod:`somod.objects`, :mod:`somod.behaviours`,
:mod:`somod.worlds`); run state comes as snapshots (:mod:`somod.state`). Bad input raises
:class:`somod.Error`, whose ``diagnostics`` say file, line, column, JSON pointer and message.
Units: metres, radians, seconds, kilograms. docs/format.md documents every field.
"""
from . import _somod
from .behaviours import AGENT_OPS, OBJECT_OPS, Argument, Behaviour, Condition, Instruction
from .diagnostics import Diagnostic, Error
from .io import (ReadResult, load_object, load_world, parse_behaviours, parse_condition,
                 parse_instructions, posture_names, print_behaviour, print_condition,
                 print_instruction, print_instructions, read_object, read_object_text,
                 read_world, read_world_text, resource_dir, save_object, save_world,
                 validate_object, write_object, write_world)
from .objects import (Action, Command, CommandMove, CommandParameter, Description, Gesture,
                      Geometry, Material, Part, Position, SmartObject, Transform, Variable)
from .runtime import Model, Run, compile_world, perceiver_names
from .service import PerceptionClient, ServiceError
from .state import AgentState, ArmState, Event, InstanceState, Percept
from .worlds import Agent, Light, ObjectInstance, Perception, Place, World

__version__: str = _somod.version
"""The somod release this module belongs to."""

__all__ = [
    "AGENT_OPS", "OBJECT_OPS", "Action", "Agent", "AgentState", "Argument", "ArmState",
    "Behaviour", "Command", "CommandMove", "CommandParameter", "Condition", "Description",
    "Diagnostic", "Error", "Event", "Gesture", "Geometry", "InstanceState", "Instruction",
    "Light", "Material", "Model", "ObjectInstance", "Part", "Percept", "Perception",
    "PerceptionClient", "Place",
    "Position", "ReadResult", "Run", "ServiceError", "SmartObject", "Transform", "Variable", "World",
    "compile_world", "load_object", "load_world", "parse_behaviours", "parse_condition",
    "parse_instructions", "perceiver_names", "posture_names", "print_behaviour",
    "print_condition", "print_instruction", "print_instructions", "read_object",
    "read_object_text", "read_world", "read_world_text", "resource_dir", "save_object",
    "save_world", "validate_object", "write_object", "write_world",
]
