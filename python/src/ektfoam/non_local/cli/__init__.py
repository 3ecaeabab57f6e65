"""Entry modules of the non-local commands (one module per ``ektfoam`` sub-command)."""
