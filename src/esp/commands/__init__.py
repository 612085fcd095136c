"""Command groups of the `esp` CLI beyond the core ones (see esp.cli.COMMAND_MODULES)."""
