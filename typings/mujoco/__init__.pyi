# mujoco ships no type information: its API lives in compiled extensions (_structs, _functions, _enums, ...)
# that a checker cannot read. Declare every attribute as Any so the plugin is checked everywhere else.
from typing import Any

def __getattr__(name: str) -> Any: ...
