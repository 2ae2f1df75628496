"""User-facing errors: the CLI prints them as one line and exits with code 2."""


class SmartxError(Exception):
    """A problem with the user's input or environment, explained in one line."""


class UserCodeError(SmartxError):
    """Code the user gave us (a policy) raised: the CLI prints this line and saves the
    traceback (the exception's ``__cause__``) to a file, as for a bug, but says whose it is."""


class Interrupted(Exception):
    """Ctrl-C or SIGTERM in a long run, stopped cleanly: the CLI prints the message (what was
    kept, how to resume) and exits with code 130."""
