"""Studies on the command line: the study file, its cases run as commands, ``sweep`` and ``plot``.

A study runs the other commands, so its commands are added to the console script's parser
beside them (:data:`STUDY_COMMANDS`) rather than listed with them.
"""

from types import ModuleType

from . import plot_command, sweep_command

__all__ = ["STUDY_COMMANDS"]

#: The study commands: name -> module (``configure``, ``run``, ``HELP``).
STUDY_COMMANDS: dict[str, ModuleType] = {"sweep": sweep_command, "plot": plot_command}
