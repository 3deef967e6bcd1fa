"""The smart object definition as Python objects: exactly what a .smobj file says, in the
eight interaction feature classes of the paper's Table 1.

Every class is a plain dataclass: build, read and change them freely, then validate, print
or save them with the functions of :mod:`somod`. Units are metres, radians, seconds and
kilograms; vectors are ``(x, y, z)`` tuples. Members a file has that somod does not know are
kept in ``extra`` (a dict) and written back on save. docs/format.md documents every field.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple, TypeVar, Union

from .behaviours import Behaviour

Vec3 = Tuple[float, float, float]
"""A 3-vector: metres for points, unitless for directions."""
Value = Union[bool, int, float, str]
"""A literal value of a variable: bool, int, float, or str (strings and enum values)."""


@dataclass
class Transform:
    """A rigid placement: translation (metres), then roll, pitch, yaw (radians) about the
    fixed x, y, z axes (R = Rz(yaw) Ry(pitch) Rx(roll))."""

    translation: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Material:
    """Phong surface parameters; perception shades retina pixels with them."""

    color: Vec3 = (0.7, 0.7, 0.7)
    """Linear RGB, each in [0, 1]."""
    ambient: float = 0.1
    diffuse: float = 0.7
    specular: float = 0.2
    shininess: float = 16.0
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Description:
    """Descriptions: what the object is, for people and for reasoning modules."""

    name: str = ""
    class_name: str = ""
    """The semantic class (e.g. "door"); perception classifies to it, missions find it."""
    purpose: str = ""
    design_intent: str = ""
    text: str = ""
    tags: List[str] = field(default_factory=list)
    perceptible: bool = True
    """Whether perception is trained to recognise the class."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Geometry:
    """A part's shape: an inline primitive ("box", "sphere", "cylinder", "cone", "prism",
    centred on the part origin, axis along z) or a node of a mesh file."""

    kind: str = "primitive"
    """"primitive" or "mesh"."""
    primitive: str = "box"
    size: Vec3 = (0.1, 0.1, 0.1)
    """Box edge lengths along x, y, z (metres)."""
    radius: float = 0.05
    """Sphere, cylinder, cone radius; prism circumradius (metres)."""
    height: float = 0.1
    """Cylinder, cone, prism extent along z (metres)."""
    sides: int = 3
    """Prism: sides of the base polygon (3 to 64)."""
    mesh: str = ""
    """Mesh file, relative to the object file."""
    node: str = ""
    """Node inside the mesh file; "" for the whole file."""
    extra: Dict[str, Any] = field(default_factory=dict)

    @staticmethod
    def box(size: Vec3) -> "Geometry":
        """A box with edge lengths size (metres)."""
        return Geometry(primitive="box", size=tuple(size))

    @staticmethod
    def sphere(radius: float) -> "Geometry":
        """A sphere of the given radius (metres)."""
        return Geometry(primitive="sphere", radius=radius)

    @staticmethod
    def cylinder(radius: float, height: float) -> "Geometry":
        """A cylinder along z (metres)."""
        return Geometry(primitive="cylinder", radius=radius, height=height)

    @staticmethod
    def cone(radius: float, height: float) -> "Geometry":
        """A cone along z, base at -height/2, apex at +height/2 (metres)."""
        return Geometry(primitive="cone", radius=radius, height=height)

    @staticmethod
    def prism(radius: float, height: float, sides: int = 3) -> "Geometry":
        """A right prism over a regular polygon, first vertex along +x (metres)."""
        return Geometry(primitive="prism", radius=radius, height=height, sides=sides)

    @staticmethod
    def from_mesh(mesh: str, node: str = "") -> "Geometry":
        """A node of a mesh file (any format assimp reads), relative to the object file."""
        return Geometry(kind="mesh", mesh=mesh, node=node)


@dataclass
class Part:
    """Parts: named pieces of the object, in a tree through ``parent``."""

    name: str = ""
    geometry: Geometry = field(default_factory=Geometry)
    transform: Transform = field(default_factory=Transform)
    """Placement in the parent part's frame (the object frame for a root part)."""
    parent: str = ""
    mass: float = 0.0
    """Kilograms."""
    center_of_mass: Optional[Vec3] = None
    """Metres, part frame; None for the part origin."""
    material: Material = field(default_factory=Material)
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Action:
    """Actions: one degree of freedom of one part."""

    name: str = ""
    part: str = ""
    type: str = "rotation"
    """"rotation" or "translation"."""
    axis: Vec3 = (0.0, 0.0, 1.0)
    """Direction in the part's parent frame."""
    pivot: Vec3 = (0.0, 0.0, 0.0)
    """Rotation: a point on the axis, parent frame (metres)."""
    min: float = 0.0
    """Lower limit: metres or radians."""
    max: float = 0.0
    """Upper limit: metres or radians."""
    initial: float = 0.0
    speed: float = 1.0
    """m/s or rad/s."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class CommandParameter:
    """A named parameter of a command: a target value the caller chooses."""

    name: str = ""
    min: float = 0.0
    max: float = 0.0
    default: float = 0.0
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class CommandMove:
    """One action moved by a command, to a fixed target or to a parameter's value."""

    action: str = ""
    to: Optional[float] = None
    """Target (metres or radians), or None when to_parameter names the target."""
    to_parameter: str = ""
    speed: Optional[float] = None
    """Overrides the action's speed (m/s or rad/s)."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Command:
    """Commands: named, parameterised uses of actions; all moves play together."""

    name: str = ""
    description: str = ""
    parameters: List[CommandParameter] = field(default_factory=list)
    moves: List[CommandMove] = field(default_factory=list)
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Position:
    """Positions: where an agent stands to interact; the agent faces local +x."""

    name: str = ""
    transform: Transform = field(default_factory=Transform)
    approach: Vec3 = (1.0, 0.0, 0.0)
    """Direction of the last stretch of walking, object frame."""
    capacity: int = 1
    part: str = ""
    """The part it moves with (a lift cabin); "" for none."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Gesture:
    """Gestures: how a hand takes hold of the object."""

    name: str = ""
    hand: str = "any"
    """"left", "right" or "any"."""
    posture: str = ""
    """A posture of the gesture library (see somod.posture_names()), or "" with joints."""
    posture_joints: List[float] = field(default_factory=list)
    """The 16 finger joint angles (radians) when posture is ""."""
    part: str = ""
    site: Vec3 = (0.0, 0.0, 0.0)
    """Grasp site, part frame (metres)."""
    approach: Vec3 = (0.0, 0.0, -1.0)
    """Direction the hand moves in to reach the site, part frame."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Variable:
    """Variables: typed state ("bool", "int", "float", "string", "enum") with an initial
    value."""

    name: str = ""
    type: str = "bool"
    initial: Value = False
    min: Optional[float] = None
    """int, float: smallest allowed value."""
    max: Optional[float] = None
    """int, float: largest allowed value."""
    values: List[str] = field(default_factory=list)
    """enum: the domain."""
    description: str = ""
    extra: Dict[str, Any] = field(default_factory=dict)


_Item = TypeVar("_Item")


def _named(items: List[_Item], name: str, what: str) -> _Item:
    for item in items:
        if getattr(item, "name") == name:
            return item
    raise KeyError("no %s named %r" % (what, name))


@dataclass
class SmartObject:
    """A smart object: its eight interaction feature classes plus unknown root members.

    ``path`` is where it was read from (relative mesh paths are resolved from it);
    ``source`` keeps the text it was read from so that diagnostics found later say line and
    column (None for objects built in Python)."""

    description: Description = field(default_factory=Description)
    parts: List[Part] = field(default_factory=list)
    actions: List[Action] = field(default_factory=list)
    commands: List[Command] = field(default_factory=list)
    positions: List[Position] = field(default_factory=list)
    gestures: List[Gesture] = field(default_factory=list)
    variables: List[Variable] = field(default_factory=list)
    behaviours: List[Behaviour] = field(default_factory=list)
    extra: Dict[str, Any] = field(default_factory=dict)
    version: int = 2
    """Always the current format version after migration."""
    path: str = field(default="", compare=False)
    source: Any = field(default=None, compare=False, repr=False)

    def part(self, name: str) -> Part:
        """The part of that name (KeyError when there is none)."""
        return _named(self.parts, name, "part")

    def action(self, name: str) -> Action:
        """The action of that name (KeyError when there is none)."""
        return _named(self.actions, name, "action")

    def command(self, name: str) -> Command:
        """The command of that name (KeyError when there is none)."""
        return _named(self.commands, name, "command")

    def position(self, name: str) -> Position:
        """The position of that name (KeyError when there is none)."""
        return _named(self.positions, name, "position")

    def gesture(self, name: str) -> Gesture:
        """The gesture of that name (KeyError when there is none)."""
        return _named(self.gestures, name, "gesture")

    def variable(self, name: str) -> Variable:
        """The variable of that name (KeyError when there is none)."""
        return _named(self.variables, name, "variable")

    def behaviour(self, name: str) -> Behaviour:
        """The behaviour of that name (KeyError when there is none)."""
        return _named(self.behaviours, name, "behaviour")
