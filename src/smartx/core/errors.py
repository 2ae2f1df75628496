"""User-facing errors: the CLI prints them as one line and exits with code 2."""


class SmartxError(Exception):
    """A problem with the user's input or environment, explained in one line."""


class Interrupted(Exception):
    """Ctrl-C or SIGTERM in a long run, stopped cleanly: the CLI prints the message (what was
    kept, how to resume) and exits with code 130."""
