"""``python -m tireshell.cli``: the same as the ``tireshell`` console script."""

import sys

from .main import main

sys.exit(main())
