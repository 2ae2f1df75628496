"""Layer 10: the ``smartx`` command line, one thin Typer module per command group."""
