"""The example in docs/settings.md is a valid settings file."""

import re
from pathlib import Path

from esp.evolve.settings import load_settings

DOC = Path(__file__).resolve().parents[2] / "docs" / "settings.md"


def test_documented_example_loads(tmp_path):
    block = re.search(r"```toml\n(.*?)```", DOC.read_text(), re.S).group(1)
    path = tmp_path / "example.toml"
    path.write_text(block)
    s = load_settings(path)
    assert s.selection == "proportional" and s.params_at(20) == {"duration": 10.0}
