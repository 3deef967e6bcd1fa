"""Type stubs of the _somod extension (the C++ side of the somod package)."""
from typing import Any, Dict, List, Optional, Tuple

from .behaviours import Behaviour, Condition, Instruction
from .diagnostics import Diagnostic
from .objects import SmartObject
from .state import AgentState, Event, InstanceState
from .worlds import World

version: str

class SourceText:
    """The text a definition was read from (for diagnostics' lines)."""
    @property
    def text(self) -> str: ...

def read_object_file(path: str) -> Tuple[Optional[SmartObject], List[Diagnostic], int]:
    """Reads an object file: (SmartObject or None, diagnostics, file version)."""
def read_object_text(text: str, path: str = "") -> Tuple[Optional[SmartObject], List[Diagnostic], int]:
    """Reads an object from text: (SmartObject or None, diagnostics, file version)."""
def write_object(object: SmartObject) -> str:
    """The canonical text of an object."""
def save_object(object: SmartObject, path: str) -> List[Diagnostic]:
    """Saves an object canonically and atomically; returns the diagnostics."""
def validate_object(object: SmartObject, check_files: bool = True) -> List[Diagnostic]:
    """Validates an object against the default gesture library; returns the diagnostics."""
def read_world_file(path: str) -> Tuple[Optional[World], List[Diagnostic], int]:
    """Reads a world file: (World or None, diagnostics, file version)."""
def read_world_text(text: str, path: str = "") -> Tuple[Optional[World], List[Diagnostic], int]:
    """Reads a world from text: (World or None, diagnostics, file version)."""
def write_world(world: World) -> str:
    """The canonical text of a world."""
def save_world(world: World, path: str) -> List[Diagnostic]:
    """Saves a world canonically and atomically; returns the diagnostics."""
def parse_behaviours(text: str, file: str = "") -> Tuple[List[Behaviour], List[Diagnostic]]:
    """Parses behaviour blocks: (behaviours, diagnostics)."""
def parse_instructions(text: str, file: str = "", first_line: int = 1) -> Tuple[List[Instruction], List[Diagnostic]]:
    """Parses instruction lines: (instructions, diagnostics)."""
def parse_condition(text: str, file: str = "") -> Tuple[Condition, List[Diagnostic]]:
    """Parses a condition: (condition, diagnostics)."""
def print_behaviour(behaviour: Behaviour) -> str:
    """A behaviour as a "behaviour ... end" block."""
def print_instructions(instructions: List[Instruction], indent: int = 0) -> str:
    """Instructions, one per line."""
def print_instruction(instruction: Instruction) -> str:
    """One instruction, without indent or newline."""
def print_condition(condition: Condition) -> str:
    """A condition in the textual syntax."""
def posture_names() -> List[str]:
    """Names of the postures of the default gesture library."""
def resource_dir() -> str:
    """The resource folder in use (schema, gesture library, bodies)."""

class Model:
    """A compiled world: immutable, shared by its runs."""
    @property
    def name(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def time_step(self) -> float: ...
    @property
    def seed(self) -> int: ...
    @property
    def classes(self) -> List[str]: ...
    @property
    def instances(self) -> List[str]: ...
    @property
    def agents(self) -> List[str]: ...

def compile_world_file(path: str) -> Tuple[Optional[Model], List[Diagnostic]]:
    """Reads and compiles a world file: (Model or None, diagnostics)."""
def compile_world(world: World) -> Tuple[Optional[Model], List[Diagnostic]]:
    """Compiles a World (its path anchors its files): (Model or None, diagnostics)."""
def perceiver_names() -> List[str]:
    """The perceivers this build can make."""

class Run:
    """A world being run: its state and perceiver."""
    def step(self, ticks: int = 1) -> List[Event]:
        """Advances ticks ticks; returns their events."""
    @property
    def tick(self) -> int: ...
    @property
    def time(self) -> float: ...
    @property
    def missions_ended(self) -> bool: ...
    @property
    def perceiver(self) -> str: ...
    @property
    def model(self) -> Model: ...
    def agent(self, index: int) -> AgentState:
        """Agent index now."""
    def instance(self, index: int) -> InstanceState:
        """Instance index now."""

def start_run(model: Model, seed: int = 0, perceiver: str = "") -> Tuple[Optional[Run], List[Diagnostic]]:
    """Starts a run of a model: (Run or None, diagnostics)."""

class PerceptionClient:
    """One connection to a perception service; frames as dicts."""
    def __init__(self) -> None: ...
    def connect(self, url: str, token: str = "", connect_timeout: float = 5.0,
                reply_timeout: float = 60.0) -> Dict[str, Any]:
        """Connects and says hello: the server's hello, or an error frame."""
    def request(self, frame: Dict[str, Any]) -> Dict[str, Any]:
        """Sends one frame: its answer, or an error frame when the connection failed."""
    def goodbye(self) -> None:
        """Says goodbye and closes."""
    def close(self) -> None:
        """Closes without goodbye."""
    @property
    def connected(self) -> bool: ...
