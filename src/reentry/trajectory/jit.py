"""numba options shared by the compiled flight kernels (:mod:`.lookup`, :mod:`.kernels`,
:mod:`.adaptive`, :mod:`.fast`)."""

from __future__ import annotations

import os

from reentry.errors import InputError

#: numba's inlining of the small flight helpers (table lookups, air data, the guidance law, the
#: Runge–Kutta stage) into the step loops. "always", the default: the build the benchmarks time (the 003
#: guided entry 0.96 ms against 1.38 ms with calls, measured). "never" (``REENTRY_JIT_INLINE=never``, as
#: the test suite sets it in tests/conftest.py) compiles them as calls: the same arithmetic in the same
#: order (none of these kernels is compiled with fastmath), the adaptive flight's compile ~55 → ~15
#: CPU-s. The compiled code is cached per setting only if each setting has its own ``NUMBA_CACHE_DIR``
#: (numba's cache index does not hold it).
INLINE = os.environ.get("REENTRY_JIT_INLINE", "always")
if INLINE not in ("always", "never"):
    raise InputError("REENTRY_JIT_INLINE", f"must be 'always' or 'never', got {INLINE!r}")
