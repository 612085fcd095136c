"""docs/brain.md is the rendered node table, kept up to date."""

from pathlib import Path

from esp.brain.docs import render
from esp.brain.nodes import NODE_TYPES


def test_brain_md_matches_the_node_table():
    doc = Path(__file__).parents[2] / "docs" / "brain.md"
    assert doc.read_text() == render(), "run: python -m esp.brain.docs > docs/brain.md"


def test_rendered_table_lists_every_type_with_its_formula():
    text = render()
    for t in NODE_TYPES.values():
        assert f"| `{t.name}` | {t.code} |" in text and t.formula in text
