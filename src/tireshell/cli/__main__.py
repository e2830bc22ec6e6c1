"""``python -m tireshell.cli``: the same as the ``tireshell`` console script."""

import sys

from .main import main

__all__: list[str] = []

if __name__ == "__main__":
    sys.exit(main())
