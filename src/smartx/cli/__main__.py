"""``python -m smartx.cli``: the same as the ``smartx`` command."""

from smartx.cli.main import main

main()
