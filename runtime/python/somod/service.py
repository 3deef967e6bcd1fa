"""A client of the perception service (``somod serve``, docs/protocol.md): declare a world,
then ask what an agent perceives from where it stands and looks. Every name is re-exported
by :mod:`somod`.

Answers are the protocol's frames as dicts; an error frame raises :class:`ServiceError`
with its ``code``. Units: metres, radians, seconds.
"""
from __future__ import annotations

import os
from typing import Any, Dict, List, Optional

from . import _somod


class ServiceError(Exception):
    """An error answer of the service, or a lost connection (code "connection-lost",
    "timeout", "connect-failed", ...)."""

    def __init__(self, code: str, message: str):
        super().__init__("%s: %s" % (code, message))
        self.code: str = code
        """The protocol's error code."""
        self.message: str = message


class PerceptionClient:
    """One connection to a perception service at ``url`` ("tcp://HOST:PORT"); the hello is
    sent at once. Use as a context manager to say goodbye at the end."""

    def __init__(self, url: str, token: Optional[str] = None, connect_timeout: float = 5.0,
                 reply_timeout: float = 60.0):
        self._core = _somod.PerceptionClient()
        self.hello: Dict[str, Any] = self._check(
            self._core.connect(url, token or "", connect_timeout, reply_timeout))
        """The server's hello: protocol version, capabilities, limits."""

    @staticmethod
    def _check(answer: Dict[str, Any]) -> Dict[str, Any]:
        if answer.get("type") == "error":
            raise ServiceError(answer.get("code", "error"), answer.get("message", ""))
        return answer

    def request(self, frame: Dict[str, Any]) -> Dict[str, Any]:
        """Sends one frame, returns its answer as it came (error frames included)."""
        return self._core.request(frame)

    def call(self, frame: Dict[str, Any]) -> Dict[str, Any]:
        """Sends one frame, returns its answer; an error answer, or the goodbye of a server
        that shuts down, raises ServiceError."""
        answer = self._check(self._core.request(frame))
        if answer.get("type") == "goodbye" and frame.get("type") != "goodbye":
            raise ServiceError("connection-lost", "the perception service is shutting down")
        return answer

    def declare_file(self, path: str, perceiver: Optional[str] = None) -> Dict[str, Any]:
        """Declares a world file (as the server sees it): the `declared` answer with ids."""
        frame: Dict[str, Any] = {"type": "declare", "world": {"file": os.fspath(path)}}
        if perceiver:
            frame["perceiver"] = perceiver
        return self.call(frame)

    def declare_definition(self, world: Dict[str, Any], files: Dict[str, Any],
                           perceiver: Optional[str] = None) -> Dict[str, Any]:
        """Declares a world by its JSON and the files it names (relative path to JSON, or to
        text for missions)."""
        frame: Dict[str, Any] = {"type": "declare",
                                 "world": {"definition": world, "files": files}}
        if perceiver:
            frame["perceiver"] = perceiver
        return self.call(frame)

    def query(self, agent: int, tick: int, time: float, pose: Dict[str, float],
              near: Optional[List[int]] = None, retina: bool = False,
              **fields: Any) -> Dict[str, Any]:
        """What agent ``agent`` perceives at ``tick`` (``time`` seconds) from ``pose`` (x, y,
        z, yaw, pan, tilt, vergence): the `perceived` answer (``percepts``, ``eyes``, and
        ``retina`` images when asked). Other query fields (memory, instances, seed,
        field_of_view) go as keyword arguments."""
        frame: Dict[str, Any] = {"type": "query", "agent": agent, "tick": tick, "time": time,
                                 "pose": pose, **fields}
        if near is not None:
            frame["near"] = list(near)
        if retina:
            frame["retina"] = True
        return self.call(frame)

    @property
    def connected(self) -> bool:
        """Whether the connection is open."""
        return self._core.connected

    def goodbye(self) -> None:
        """Says goodbye and closes."""
        self._core.goodbye()

    def __enter__(self) -> "PerceptionClient":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.goodbye()
