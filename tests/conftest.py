"""Suite-wide settings, applied before any test module imports numba (issue 14, the suite's CPU).

The suite compiles the flight kernels' small helpers as calls, not inlined into the step loops
(``REENTRY_JIT_INLINE=never``, :data:`reentry.trajectory.jit.INLINE`): the same arithmetic in the same
order, a third of the compile work. Measured from a cold cache on ``tests/trajectory tests/guidance``
(2 shared cores, load ~2, one other process): 166.4 + 8.3 CPU-s inlined, 114.1 + 3.4 as calls. The
inlined build, the one the benchmarks time and users run, is held to the same results by the slow test
``tests/trajectory/test_inlined_build.py``. Its compiled code goes to a cache of the suite's own
(``.pytest_cache/numba``): numba's cache index does not know the setting, so the inlined kernels cached
next to the sources are neither read nor overwritten by the suite. Either variable set by the caller is
kept. (LLVM's level, ``NUMBA_OPT=1`` against 3, was measured too: 404.3 against 412.4 CPU-s for the whole
suite, within the noise; not used.)
"""

import os
from pathlib import Path

os.environ.setdefault("REENTRY_JIT_INLINE", "never")
os.environ.setdefault("NUMBA_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".pytest_cache" / "numba"))
