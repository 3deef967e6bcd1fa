"""Snapshots of a run's state, as :class:`somod.Run` hands them out: each is a copy taken
when asked for, unaffected by later steps. Poses are numpy arrays (4 x 4 homogeneous
transforms in the world frame, metres), angles are radians."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from .objects import Value


@dataclass
class ArmState:
    """One arm of an agent."""

    side: str
    """"left" or "right"."""
    mode: str
    """"idle", "resting", "reaching" or "holding"."""
    joints: np.ndarray
    """Joint angles, radians (one per joint of the body's arm)."""
    fingers: np.ndarray
    """The 16 finger joint angles, radians (docs/format.md, hand postures)."""
    palm: np.ndarray
    """Palm centre, world, metres (3,)."""
    attached_instance: str
    """Instance of the part that follows the hand; "" for none."""
    attached_part: str


@dataclass
class Percept:
    """What an agent perceives of one object (the paper's section 6.2 answer)."""

    class_name: str
    """"" when unknown."""
    instance: str
    """The instance it maps to; "" for none."""
    part: str
    """The part seen; "" for the whole object."""
    whole: bool
    """Whole object, or a primitive seen as part of a larger shape."""
    position: np.ndarray
    """World, metres (3,)."""
    error: float
    """Metres: one standard deviation of the position along its worst direction (0 from the
    oracle)."""
    covariance: np.ndarray
    """The position's covariance, world, square metres (3, 3); docs/perception.md, "The
    visual memory"."""
    distance: float
    """From the eyes, metres."""
    confidence: float
    """In [0, 1]."""
    evidence: dict
    """The looks' class evidence fused: a natural log per class name of the world, relative to
    the best (0), never below -9; {} where perception gives none (the oracle).
    docs/perception.md, "Class evidence fused over looks"."""


@dataclass
class AgentState:
    """One agent: where it is, what its head, eyes and arms do, what it perceives and
    where its mission is."""

    name: str
    pose: np.ndarray
    """Base frame in the world (x forward, y left, z up), 4 x 4."""
    x: float
    y: float
    z: float
    yaw: float
    pan: float
    tilt: float
    vergence: float
    mission_status: str
    """"idle" (no mission), "running", "completed" or "failed"."""
    mission: str
    task: Optional[int]
    """Index of the current task; None when there is none."""
    task_name: str
    step: Optional[int]
    failure: str
    """Why the mission failed; "" otherwise."""
    instance: str
    """Instance whose behaviour the agent runs; "" for none."""
    behaviour: str
    contact: bool
    """A hand touches or holds something."""
    held_mass: float
    """Kilograms in the hands."""
    arms: List[ArmState] = field(default_factory=list)
    percepts: List[Percept] = field(default_factory=list)


@dataclass
class InstanceState:
    """One object instance: its variables, actions and parts now."""

    name: str
    class_name: str
    file: str
    variables: Dict[str, Value]
    actions: Dict[str, float]
    """Action values, metres or radians."""
    playing: List[str]
    """Actions a command drives now."""
    part_poses: Dict[str, np.ndarray]
    """World pose of each part, 4 x 4."""


@dataclass(frozen=True)
class Event:
    """Something that happened in a tick (what `somod run` prints)."""

    tick: int
    time: float
    """Seconds."""
    agent: str
    """"" for the world."""
    kind: str
    """E.g. "task-started", "object-found", "claim-refused"."""
    message: str
