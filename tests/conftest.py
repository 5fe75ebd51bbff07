"""Suite-wide settings, applied before any test module imports numba (issue 14, the suite's CPU).

numba compiles the suite's kernels at LLVM optimization level 1 (``NUMBA_OPT``, 3 by default) into a cache
of the suite's own (``.pytest_cache/numba``, so that the optimized kernels cached next to the sources for
``make demo``, the benchmarks and users are neither read nor overwritten by these). The kernels compute the
same numbers at either level, but for the two compiled with reassociation and contraction (``fastmath``: the
panel method's dot product and the dense solve's products), whose sums a level may order differently, at
rounding level; every test keeps its tolerance. What the level changes is the compile time of the large
inlined flight kernels against their run time, measured from a cold cache on ``tests/trajectory
tests/guidance`` (2 shared cores, load ~2): 193 + 9 CPU-s at level 3, 157 + 9 at level 1, 208 + 8 at level 0
(the kernels then run slowly enough to cost more than the compile saves); ``tests/aero tests/thermal``: 77 +
5 at 3, 74 + 5 at 1. Either variable set by the caller is kept. The benchmarks (``benchmarks/``) time the
level-3 kernels.
"""

import os
from pathlib import Path

os.environ.setdefault("NUMBA_OPT", "1")
os.environ.setdefault("NUMBA_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".pytest_cache" / "numba"))
