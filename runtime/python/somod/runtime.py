"""Running worlds: compile a world into an immutable :class:`Model`, start a :class:`Run`,
step it and read agent and object state (docs/running.md). Every name is re-exported by
:mod:`somod`."""
from __future__ import annotations

import os
from typing import List, Union

from . import _somod
from .diagnostics import Diagnostic, Error, raise_on_errors
from .state import AgentState, Event, InstanceState
from .worlds import World


class Model:
    """A compiled world: objects, geometry, bodies and missions resolved once, shared by
    every run made from it. Made by :func:`compile_world`."""

    def __init__(self, core: "_somod.Model", diagnostics: List[Diagnostic]):
        self._core = core
        self.diagnostics: List[Diagnostic] = diagnostics
        """What compiling found (warnings; errors prevent a model)."""

    @property
    def name(self) -> str:
        """The world's name."""
        return self._core.name

    @property
    def file(self) -> str:
        """The world file ("" for a world built in Python without a path)."""
        return self._core.file

    @property
    def time_step(self) -> float:
        """Seconds per tick."""
        return self._core.time_step

    @property
    def classes(self) -> List[str]:
        """Sorted class names of the world's objects."""
        return self._core.classes

    @property
    def instances(self) -> List[str]:
        """Names of the object instances."""
        return self._core.instances

    @property
    def agents(self) -> List[str]:
        """Names of the agents."""
        return self._core.agents


def compile_world(world: Union[World, str, "os.PathLike[str]"]) -> Model:
    """Compiles a world, given as a :class:`somod.World` or a path to a .world.json; raises
    :class:`somod.Error` with every diagnostic when it has errors."""
    if isinstance(world, World):
        core, diagnostics = _somod.compile_world(world)
        what = world.path or "world"
    else:
        what = os.fspath(world)
        core, diagnostics = _somod.compile_world_file(what)
    raise_on_errors("%s: cannot compile the world" % what, diagnostics)
    if core is None:
        raise Error("%s: cannot compile the world" % what, diagnostics)
    return Model(core, diagnostics)


def perceiver_names() -> List[str]:
    """The perceivers this build can give a run."""
    return _somod.perceiver_names()


class Run:
    """A world being run, tick by tick, in the closed loop of the paper's Figure 2.

    ``perceiver`` chooses how every agent perceives ("oracle", or whatever
    :func:`perceiver_names` lists); "" uses the one the world's agents name. ``seed`` 0 takes
    the world's. Raises :class:`somod.Error` when the run cannot start."""

    def __init__(self, model: Union[Model, World, str, "os.PathLike[str]"], seed: int = 0,
                 perceiver: str = ""):
        if not isinstance(model, Model):
            model = compile_world(model)
        self.model: Model = model
        """The compiled world."""
        core, diagnostics = _somod.start_run(model._core, seed, perceiver)
        raise_on_errors("%s: cannot start the run" % (model.file or model.name), diagnostics)
        self._core = core

    def step(self, ticks: int = 1) -> List[Event]:
        """Advances ticks ticks (each model.time_step seconds); returns their events."""
        return self._core.step(ticks)

    def run_to_end(self, max_ticks: int = 100000) -> List[Event]:
        """Steps until every mission has ended or max_ticks ticks were done in all; returns
        the events."""
        events: List[Event] = []
        while not self.missions_ended and self.tick < max_ticks:
            events += self._core.step(min(50, max_ticks - self.tick))
        return events

    @property
    def tick(self) -> int:
        """Ticks done so far."""
        return self._core.tick

    @property
    def time(self) -> float:
        """Simulated seconds so far."""
        return self._core.time

    @property
    def missions_ended(self) -> bool:
        """Whether every agent's mission has ended (completed, failed, or none)."""
        return self._core.missions_ended

    @property
    def perceiver(self) -> str:
        """The perceiver every agent uses."""
        return self._core.perceiver

    @property
    def agents(self) -> List[AgentState]:
        """Every agent now."""
        return [self._core.agent(i) for i in range(len(self.model.agents))]

    def agent(self, which: Union[int, str]) -> AgentState:
        """An agent now, by index or name (IndexError or KeyError when there is none)."""
        return self._core.agent(_index(which, self.model.agents, "agent"))

    @property
    def instances(self) -> List[InstanceState]:
        """Every object instance now."""
        return [self._core.instance(i) for i in range(len(self.model.instances))]

    def instance(self, which: Union[int, str]) -> InstanceState:
        """An object instance now, by index or name."""
        return self._core.instance(_index(which, self.model.instances, "instance"))


def _index(which: Union[int, str], names: List[str], what: str) -> int:
    if isinstance(which, str):
        if which not in names:
            raise KeyError("no %s named %r (there are: %s)" % (what, which, ", ".join(names)))
        return names.index(which)
    return which + len(names) if which < 0 else which


__all__ = ["Model", "Run", "compile_world", "perceiver_names"]
