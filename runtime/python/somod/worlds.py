"""Worlds as Python objects: what a .world.json file says (docs/format.md, World files).

Object instances placed in the world, lights, named places, and agents with their bodies,
perception settings and missions. Units are metres, radians and seconds.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Union

from .objects import Transform, Value, Vec3


@dataclass
class Light:
    """A point light."""

    position: Vec3 = (0.0, 0.0, 3.0)
    """Metres."""
    color: Vec3 = (1.0, 1.0, 1.0)
    """Linear RGB in [0, 1]."""
    intensity: float = 1.0
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Place:
    """A named place that missions can go to."""

    name: str = ""
    position: Vec3 = (0.0, 0.0, 0.0)
    """Metres (z ignored for walking)."""
    heading: float = 0.0
    """Radians about z."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class ObjectInstance:
    """One smart object placed in the world."""

    name: str = ""
    file: str = ""
    """The .smobj, relative to the world file."""
    pose: Transform = field(default_factory=Transform)
    variables: Dict[str, Value] = field(default_factory=dict)
    """Initial values overriding the object's, by variable name."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Perception:
    """How an agent perceives."""

    perceiver: str = "retina"
    """"retina" (simulated eyes) or "oracle" (the true world)."""
    retina: str = "1d"
    """"1d" strip or "2d" image."""
    width: int = 128
    """Pixels per retina row."""
    height: int = 1
    """Rows (1 for a 1D strip)."""
    field_of_view: float = 1.0
    """Horizontal, radians."""
    noise: float = 0.02
    """Standard deviation of retina intensity noise."""
    range: float = 6.0
    """Attention radius, metres."""
    model: str = ""
    """Trained classifier file; "" for the default."""
    confidence: float = 0.6
    """Below this a classification is "unknown"."""
    odometry_noise: float = 0.0
    """Standard deviation, metres per metre walked."""
    memory: float = 2.5
    """Seconds a percept not seen again is remembered."""
    refresh: float = 1.0
    """Seconds after which a region already classified is classified again."""
    saccade_interval: float = 0.0
    """Seconds after a look that recognised a region with no saccade (0: one may come every tick)."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class Agent:
    """One agent: its body, where it starts, how it perceives and its mission."""

    name: str = ""
    body: Union[str, Dict[str, Any]] = "humanoid"
    """A body preset name, or {"preset": NAME, ...overrides} (docs/running.md, Bodies)."""
    pose: Transform = field(default_factory=Transform)
    """Start on the floor: x, y and yaw are used."""
    perception: Perception = field(default_factory=Perception)
    mission: str = ""
    """The .mission file, relative to the world file; "" for none."""
    extra: Dict[str, Any] = field(default_factory=dict)


@dataclass
class World:
    """A world. ``path`` anchors the relative files it names (objects, missions)."""

    name: str = ""
    time_step: float = 0.02
    """Seconds per tick."""
    seed: int = 1
    """Default seed of the run's random numbers."""
    ambient: float = 0.2
    """Ambient light level in [0, 1]."""
    saccades_per_tick: int = 0
    """Saccades all retina agents together may make in one tick; 0: no limit."""
    lights: List[Light] = field(default_factory=list)
    places: List[Place] = field(default_factory=list)
    objects: List[ObjectInstance] = field(default_factory=list)
    agents: List[Agent] = field(default_factory=list)
    extra: Dict[str, Any] = field(default_factory=dict)
    version: int = 1
    path: str = field(default="", compare=False)
    source: Any = field(default=None, compare=False, repr=False)
