"""A one-line progress display for `esp evolve` on stderr.

On a terminal the line is rewritten in place; otherwise (logs, pipes) one plain line is
printed per generation, so a log file reads as a table.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO


def _clock(seconds: float) -> str:
    seconds = max(0, int(round(seconds)))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class Progress:
    """Call `update(stats)` once per generation and `close()` at the end."""

    def __init__(self, total: int, *, stream: TextIO | None = None, label: str = ""):
        self.total = total
        self.stream = stream if stream is not None else sys.stderr
        # The first generation shown (later than 0 on a resumed run) anchors the estimate.
        self.first: int | None = None
        self.label = f"{label} " if label else ""
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._began = time.monotonic()
        self._open = False

    def line(self, stats) -> str:
        done = stats.generation + 1
        if self.first is None:
            self.first = stats.generation
        elapsed = time.monotonic() - self._began
        per_gen = elapsed / max(1, done - self.first)
        left = per_gen * (self.total - done)
        return (f"{self.label}generation {stats.generation} ({done}/{self.total})  "
                f"best {stats.best:.4f}  mean {stats.mean:.4f}  "
                f"{stats.evals_per_second:.1f} evals/s  left {_clock(left)}")

    def update(self, stats) -> None:
        text = self.line(stats)
        if self.tty:
            # \r and clear-to-end-of-line: rewrite the same line.
            self.stream.write("\r\x1b[2K" + text)
            self._open = True
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def close(self) -> None:
        if self._open:
            self.stream.write("\n")
            self.stream.flush()
            self._open = False
