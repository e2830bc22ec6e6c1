"""The ``tireshell`` command line: the parser, one module per command, and the formatter."""

from .main import main

__all__ = ["main"]
