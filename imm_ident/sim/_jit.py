"""numba for the simulator kernels, with the compiled kernels shipped in the package.

Compiling the two kernels takes 6-7 s (servo) and about 3 s (valve) of CPU, once per
install: too long for the first `imm-ident simulate` or `validate` on a fresh machine.
So the package carries numba's cache of them in `imm_ident/sim/kernel_cache/`, built
for a generic x86-64 CPU (`NUMBA_CPU_NAME=generic`: the cache key holds the CPU, and a
cache built for this machine's CPU would not load on another one). The kernels are
scalar code, and the generic build runs as fast as the native one (and gives the same
results bit for bit; tests/test_sim_cache.py checks both).

numba keys its cache on the kernel file's content (sha256), its own version, the
Python version and the target; where any differs (another numba, another platform, a
changed kernel) it compiles once, as without a shipped cache, and writes the result
where it can (here, else numba's usual places). `python -m imm_ident.sim.build_cache`
rebuilds the shipped cache after a kernel change; the tests fail until it is rebuilt.

`NUMBA_CPU_NAME`, `NUMBA_CACHE_DIR` set by the user win: with `NUMBA_CACHE_DIR` numba's
own locator is used, so a benchmark can time a compilation from an empty cache; with
another CPU target (or numba set up before this module) the shipped cache is left
alone and numba's usual places are used.

This module must be imported before numba is (it sets the CPU name numba reads at
import); the kernels import `njit` from here.
"""

from __future__ import annotations

import functools
import os
from pathlib import Path

os.environ.setdefault("NUMBA_CPU_NAME", "generic")
os.environ.setdefault("NUMBA_CPU_FEATURES", "")

from numba import njit  # noqa: E402
from numba.core import caching as _caching  # noqa: E402
from numba.core import config as _config  # noqa: E402

CACHE_DIR = Path(__file__).resolve().parent / "kernel_cache"
KERNEL_FILES = ("servo_kernel.py", "_valve_kernel.py")

__all__ = ["CACHE_DIR", "KERNEL_FILES", "njit"]


class ShippedCacheLocator(_caching._SourceFileBackedLocatorMixin, _caching._CacheLocator):
    """numba cache locator: the kernels of this package cache in `kernel_cache/`."""

    def __init__(self, py_func, py_file):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno

    def get_cache_path(self):
        return str(CACHE_DIR)

    @classmethod
    def from_function(cls, py_func, py_file):
        if _config.CACHE_DIR:  # the user's NUMBA_CACHE_DIR
            return None
        if not _generic_target():
            # numba was set up before this module (or for another CPU): what it compiles
            # would not load elsewhere, so it does not go into the shipped cache
            return None
        path = Path(py_file).resolve()
        if path.parent != CACHE_DIR.parent or path.name not in KERNEL_FILES:
            return None
        # numba writes a new compilation beside the shipped ones; an install without
        # write access there uses numba's usual places (and compiles once)
        if not os.access(CACHE_DIR, os.R_OK | os.W_OK):
            return None
        return cls(py_func, py_file)


@functools.lru_cache(maxsize=None)
def _generic_target() -> bool:
    from numba.core.registry import cpu_target

    return tuple(cpu_target.target_context.codegen().magic_tuple()[1:]) == ("generic", "")


def _install() -> None:
    classes = _caching.CacheImpl._locator_classes
    if ShippedCacheLocator not in classes:
        classes.insert(0, ShippedCacheLocator)


_install()
