"""Fixtures of the viewer tests (helpers live in viewer_support.py)."""

from viewer_support import artifacts  # noqa: F401
