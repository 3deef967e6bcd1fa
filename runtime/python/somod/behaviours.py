"""Behaviours as Python objects: the syntax tree of docs/behaviour-language.md.

The same tree prints to the textual syntax (:func:`somod.print_behaviour`) and parses from
it (:func:`somod.parse_behaviours`); object files store it as structured JSON.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Union

Value = Union[bool, int, float, str]
"""A literal value: bool, int, float, or str (strings and enum values)."""

OBJECT_OPS = ("check", "wait_until", "set", "play", "join", "wait", "call")
"""Instructions that act on the object."""
AGENT_OPS = ("goto", "look", "gesture", "attach", "release", "rest")
"""Instructions that move the agent running the behaviour."""


@dataclass
class Condition:
    """A boolean condition over object variables.

    kind "compare" compares ``variable`` with ``value`` by ``op`` ("==", "!=", "<", "<=",
    ">", ">="); "all" and "any" combine two or more ``operands``; "not" negates its one."""

    kind: str = "compare"
    variable: str = ""
    op: str = "=="
    value: Value = False
    operands: List["Condition"] = field(default_factory=list)

    @staticmethod
    def compare(variable: str, op: str, value: Value) -> "Condition":
        """variable op value."""
        return Condition(variable=variable, op=op, value=value)

    @staticmethod
    def all_of(*operands: "Condition") -> "Condition":
        """Every operand holds."""
        return Condition(kind="all", operands=list(operands))

    @staticmethod
    def any_of(*operands: "Condition") -> "Condition":
        """At least one operand holds."""
        return Condition(kind="any", operands=list(operands))

    @staticmethod
    def negate(operand: "Condition") -> "Condition":
        """The operand does not hold."""
        return Condition(kind="not", operands=[operand])


@dataclass
class Argument:
    """One argument of a play instruction: a command parameter and its value (in the unit
    of the parameter)."""

    name: str = ""
    value: float = 0.0


@dataclass
class Instruction:
    """One instruction; which fields matter depends on ``op`` (see the field notes)."""

    op: str = "comment"
    """"check", "wait_until", "set", "play", "join", "wait", "call", "goto", "look",
    "gesture", "attach", "release", "rest" or "comment"."""
    target: str = ""
    """set: variable; play: command; call: behaviour; goto: position; look: part or
    position; gesture: gesture; attach, release: part."""
    condition: Optional[Condition] = None
    """check, wait_until."""
    timeout: Optional[float] = None
    """wait_until: seconds."""
    mode: str = "="
    """set: "=", "+=" or "-="."""
    value: Value = False
    """set."""
    arguments: List[Argument] = field(default_factory=list)
    """play."""
    wait: bool = True
    """play: False for nowait."""
    seconds: float = 0.0
    """wait."""
    hand: str = "any"
    """gesture, attach, release, rest: "left", "right" or "any"."""
    comment: str = ""
    """comment: its text; others: a trailing comment."""
    extra: Dict[str, Any] = field(default_factory=dict)

    @property
    def agent_side(self) -> bool:
        """True for instructions that move the agent."""
        return self.op in AGENT_OPS


@dataclass
class Behaviour:
    """An interaction plan: a guarded list of instructions run by up to ``capacity``
    agents at once, available while ``precondition`` holds (None: always)."""

    name: str = ""
    description: str = ""
    capacity: int = 1
    precondition: Optional[Condition] = None
    instructions: List[Instruction] = field(default_factory=list)
    comment: str = ""
    """Trailing comment of the header line in the text form."""
    extra: Dict[str, Any] = field(default_factory=dict)
