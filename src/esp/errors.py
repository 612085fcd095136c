"""The error types esp raises on purpose. Anything else escaping is a bug."""

from __future__ import annotations


class EspError(Exception):
    """Base of every deliberate esp error; the CLI prints it without a traceback."""


class InputError(EspError):
    """A file or value given by the user is invalid.

    source: the file (or "<argument>") the value came from; field: a dotted path to
    the bad value, e.g. "brain[3].params.frequency"; reason: what is wrong, in words.
    """

    def __init__(self, source: str, field: str, reason: str):
        self.source = source
        self.field = field
        self.reason = reason
        where = f"{source}: {field}" if field else source
        super().__init__(f"{where}: {reason}")


class ExpressionError(EspError):
    """A genome that cannot become a creature (e.g. over the segment cap).

    During evolution this is a scored failure, recorded with its reason, not a crash.
    """


class RunError(EspError):
    """A run folder or database cannot be used as asked (missing, busy, incompatible)."""
