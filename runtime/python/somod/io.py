"""Reading, writing and validating smart objects and worlds; the behaviour language's
parser and printer. Every function is re-exported by :mod:`somod`."""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Generic, List, Optional, TypeVar, Union

from . import _somod
from .behaviours import Behaviour, Condition, Instruction
from .diagnostics import Diagnostic, Error, raise_on_errors
from .objects import SmartObject
from .worlds import World

PathLike = Union[str, "os.PathLike[str]"]
"""A file path: str or pathlib.Path."""
_T = TypeVar("_T")


@dataclass
class ReadResult(Generic[_T]):
    """What a reader found: the definition (None when the text was not a readable object or
    world), every diagnostic, and the format version the file had before migration. A
    definition with errors is still given, so that tools can show a broken file."""

    value: Optional[_T]
    diagnostics: List[Diagnostic] = field(default_factory=list)
    file_version: int = 0

    @property
    def ok(self) -> bool:
        """True when there is a definition and no error."""
        return self.value is not None and not any(d.is_error for d in self.diagnostics)


def _value_or_raise(result: ReadResult[_T], path: PathLike) -> _T:
    raise_on_errors(os.fspath(path), result.diagnostics)
    if result.value is None:  # not reachable: no value always comes with an error
        raise Error("%s: could not be read" % os.fspath(path), result.diagnostics)
    return result.value


def read_object(path: PathLike) -> ReadResult[SmartObject]:
    """Reads an object file (.smobj), migrating older versions; never raises for bad input."""
    return ReadResult(*_somod.read_object_file(os.fspath(path)))


def read_object_text(text: str, path: PathLike = "") -> ReadResult[SmartObject]:
    """Reads an object from text; path names it in diagnostics and anchors mesh paths."""
    return ReadResult(*_somod.read_object_text(text, os.fspath(path)))


def load_object(path: PathLike) -> SmartObject:
    """Reads an object file; raises :class:`somod.Error` (with the diagnostics) when it
    cannot be read or has errors."""
    return _value_or_raise(read_object(path), path)


def write_object(obj: SmartObject) -> str:
    """The canonical text of an object (stable member order, two-space indent)."""
    return _somod.write_object(obj)


def save_object(obj: SmartObject, path: PathLike) -> None:
    """Saves an object canonically and atomically; raises :class:`somod.Error` on failure
    (the old file is then untouched)."""
    raise_on_errors(os.fspath(path), _somod.save_object(obj, os.fspath(path)))


def validate_object(obj: SmartObject, check_files: bool = True) -> List[Diagnostic]:
    """Every finding of the validator (references, names, domains, guards, cycles, ranges,
    and, with check_files, that mesh files exist). The object is valid when none is an
    error."""
    return _somod.validate_object(obj, check_files)


def read_world(path: PathLike) -> ReadResult[World]:
    """Reads a world file (.world.json); never raises for bad input."""
    return ReadResult(*_somod.read_world_file(os.fspath(path)))


def read_world_text(text: str, path: PathLike = "") -> ReadResult[World]:
    """Reads a world from text; path anchors the files it names."""
    return ReadResult(*_somod.read_world_text(text, os.fspath(path)))


def load_world(path: PathLike) -> World:
    """Reads a world file; raises :class:`somod.Error` when it cannot be read or has
    errors."""
    return _value_or_raise(read_world(path), path)


def write_world(world: World) -> str:
    """The canonical text of a world."""
    return _somod.write_world(world)


def save_world(world: World, path: PathLike) -> None:
    """Saves a world canonically and atomically; raises :class:`somod.Error` on failure."""
    raise_on_errors(os.fspath(path), _somod.save_world(world, os.fspath(path)))


def parse_behaviours(text: str, file: str = "") -> List[Behaviour]:
    """Parses "behaviour NAME ... end" blocks of the textual syntax; raises
    :class:`somod.Error` (with line and column in each diagnostic) on syntax errors."""
    behaviours, diagnostics = _somod.parse_behaviours(text, file)
    raise_on_errors(file or "<text>", diagnostics)
    return behaviours


def parse_instructions(text: str, file: str = "", first_line: int = 1) -> List[Instruction]:
    """Parses instruction lines (a behaviour body); first_line offsets reported lines."""
    instructions, diagnostics = _somod.parse_instructions(text, file, first_line)
    raise_on_errors(file or "<text>", diagnostics)
    return instructions


def parse_condition(text: str, file: str = "") -> Condition:
    """Parses one condition, e.g. "state == closed and locked == false"."""
    condition, diagnostics = _somod.parse_condition(text, file)
    raise_on_errors(file or "<text>", diagnostics)
    return condition


def print_behaviour(behaviour: Behaviour) -> str:
    """A behaviour in the textual syntax, as a "behaviour ... end" block."""
    return _somod.print_behaviour(behaviour)


def print_instructions(instructions: List[Instruction], indent: int = 0) -> str:
    """Instructions in the textual syntax, one per line, indented by indent spaces."""
    return _somod.print_instructions(instructions, indent)


def print_instruction(instruction: Instruction) -> str:
    """One instruction in the textual syntax."""
    return _somod.print_instruction(instruction)


def print_condition(condition: Condition) -> str:
    """A condition in the textual syntax, parenthesised only where needed."""
    return _somod.print_condition(condition)


def posture_names() -> List[str]:
    """The postures of the default gesture library (plus $SOMOD_POSTURES files)."""
    return _somod.posture_names()


def resource_dir() -> str:
    """The resource folder in use: $SOMOD_RESOURCE_DIR, else share/somod of the prefix the
    library is installed in, else the source tree's resources/."""
    return _somod.resource_dir()


__all__ = [
    "Error", "ReadResult", "read_object", "read_object_text", "load_object", "write_object",
    "save_object", "validate_object", "read_world", "read_world_text", "load_world",
    "write_world", "save_world", "parse_behaviours", "parse_instructions", "parse_condition",
    "print_behaviour", "print_instructions", "print_instruction", "print_condition",
    "posture_names", "resource_dir",
]
