"""Suite-wide settings: hypothesis runs the same examples on every run.

The property tests hunt for bad input; in the suite they must give the same verdict on every
machine and every run (a failure found once is found again), so their examples are derived
from the test, not drawn at random.  Set ``HYPOTHESIS_PROFILE=explore`` to draw new examples
(and ``benchmarks/fuzz_cli.py`` hunts at random at the command line).
"""

from __future__ import annotations

import os

try:
    from hypothesis import settings
except ImportError:  # pragma: no cover - the property tests skip themselves
    pass
else:
    settings.register_profile("suite", derandomize=True, deadline=None)
    settings.register_profile("explore", derandomize=False, deadline=None)
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "suite"))
