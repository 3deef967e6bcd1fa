"""Diagnostics: what somod found about a file, and the exception that carries them."""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional


@dataclass(frozen=True)
class Diagnostic:
    """One finding about one place in one file."""

    severity: str
    """"error", "warning" or "note"; only errors make a file invalid."""
    code: str
    """Stable identifier, e.g. "unknown-reference" (docs/format.md, Diagnostics)."""
    file: str
    pointer: str
    """RFC 6901 JSON pointer to the member concerned; "" for non-JSON text."""
    line: int
    """1-based; 0 when unknown."""
    column: int
    """1-based, in code points; 0 when unknown."""
    message: str
    suggestion: str
    """An obvious fix ("did you mean 'front'?"), or ""."""
    text: str
    """The compiler-style line: file:line:col: severity: message (suggestion) [pointer]."""

    def __str__(self) -> str:
        return self.text

    @property
    def is_error(self) -> bool:
        """True for errors."""
        return self.severity == "error"


class Error(Exception):
    """Raised when somod cannot do what was asked because the input has errors (or a file
    cannot be read or written); ``diagnostics`` holds every finding."""

    def __init__(self, message: str, diagnostics: Optional[List[Diagnostic]] = None):
        super().__init__(message)
        self.diagnostics: List[Diagnostic] = list(diagnostics or [])
        """Every finding, errors and warnings."""

    @property
    def errors(self) -> List[Diagnostic]:
        """The diagnostics that are errors."""
        return [d for d in self.diagnostics if d.is_error]


def raise_on_errors(what: str, diagnostics: List[Diagnostic]) -> None:
    """Raises Error naming the first error (and how many more) when there is one."""
    errors = [d for d in diagnostics if d.is_error]
    if not errors:
        return
    more = " (and %d more errors)" % (len(errors) - 1) if len(errors) > 1 else ""
    raise Error("%s: %s%s" % (what, errors[0].text, more), diagnostics)
