"""Arrays handed to compiled (numba) kernels (layer 0): each one writable and C-contiguous, so that a
kernel is compiled for one signature whatever its callers pass — a mesh's read-only arrays, a strided
slice or an ``np.broadcast_to`` view would each compile it again (seconds on a fresh clone, where numba
has no cache)."""

from __future__ import annotations

import numpy as np


def kernel_arrays(*args, dtype=None) -> tuple:
    """``args`` with every numpy array made writable and C-contiguous (copied only if it is not; cast to
    ``dtype`` when given), everything else as it was."""
    return tuple(np.require(a, dtype, "CW") if isinstance(a, np.ndarray) else a for a in args)
