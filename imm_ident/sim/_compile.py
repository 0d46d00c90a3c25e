"""How the simulator kernels are compiled: `numba.njit(cache=True)`, the first time announced.

numba compiles a kernel on its first call in an environment and keeps the machine code
in its own cache, where it loads it from in every later run: in `__pycache__` beside
the kernel's module when that is writable (a source checkout, an install the user owns),
else in the user's cache directory (`~/.cache/numba`, for a read-only site-packages),
or in `NUMBA_CACHE_DIR` when that is set. The cache is keyed on the kernel's source,
numba's version, the Python version and this machine's CPU, so whatever of these
changes, the next run compiles once again. Nothing here changes numba's settings, its
CPU target or the process environment.

numba checks only the file of a cached function for changes, not the files of the
helpers compiled into it (numba/numba#6845). A kernel whose helpers live in other
modules therefore takes `source_stamp` of those modules as an argument and compares it
with the stamp it was compiled with (a module constant, frozen into the machine code):
when they differ, the cached code is older than a helper's source, the kernel returns
`STALE` at once, and `fresh_call` recompiles it (`Dispatcher.recompile`, which also
replaces the cache entry) and calls it again.

Where numba finds no writable place at all (a read-only install run by a user without
a writable home, no `NUMBA_CACHE_DIR`), the kernels are compiled in every run instead,
and the announcement says so.
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path
from types import ModuleType
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from numba import njit
from numba.core import event
from numba.extending import register_jitable

# numba's options for every function of the kernels. error_model "numpy": a division by
# zero gives inf or nan (which the kernels report as a non-finite state) instead of a
# check and an exception path at every division. No reference counting (`_nrt`, as
# numba's documentation of `register_jitable` shows it): nothing in the kernels
# allocates (the callers pass every array), and counting the arrays passed between the
# functions made a run 35-40 % slower.
OPTIONS: dict[str, Any] = {"error_model": "numpy", "_nrt": False}

# the status a kernel returns when its machine code is older than its helpers' sources
STALE = -1

# modules whose kernels numba could not cache (no writable cache directory)
_UNCACHED: set[str] = set()


def kernel(func: Callable) -> Any:
    """A compiled function called from Python: `numba.njit(cache=True)`, or without the
    cache where numba has no place for it."""
    try:
        return njit(cache=True, **OPTIONS)(func)
    except RuntimeError:
        # numba's "cannot cache function ...: no locator available": nowhere to write.
        # Compiling in every run is slow, not wrong.
        _UNCACHED.add(func.__module__)
        return njit(**OPTIONS)(func)


def helper(func: Callable) -> Callable:
    """A function called only from compiled ones (`numba.extending.register_jitable`): it
    is compiled into their code, with no cache entry or Python wrapper of its own, and
    stays a plain Python function when called from Python."""
    return register_jitable(**OPTIONS)(func)


class _Announcer(event.Listener):
    """Says on stderr, once, that numba has started compiling a kernel of `module`."""

    def __init__(self, module: str, what: str, seconds: float):
        self.module, self.what, self.seconds = module, what, seconds
        self.said = False

    def on_start(self, ev: event.Event) -> None:
        if self.said or ev.data["dispatcher"].py_func.__module__ != self.module:
            return
        self.said = True
        if self.module in _UNCACHED:
            after = "numba has no writable cache directory here, so every run compiles again: set NUMBA_CACHE_DIR"
            print(f"compiling the {self.what} (about {self.seconds:.0f} s; {after})", file=sys.stderr, flush=True)
        else:
            print(f"compiling the {self.what} (first run, about {self.seconds:.0f} s; cached after)", file=sys.stderr, flush=True)

    def on_end(self, ev: event.Event) -> None:
        pass


@contextmanager
def announced(dispatcher: Any, what: str, seconds: float) -> Iterator[None]:
    """Around a call of the compiled `dispatcher` (a `kernel`): if numba compiles (a cache
    miss, not a load from its cache), one line on stderr saying what and for about how long."""
    if dispatcher.signatures:  # compiled or loaded in this process already
        yield
        return
    with event.install_listener("numba:compile", _Announcer(dispatcher.py_func.__module__, what, seconds)):
        yield


def source_stamp(*modules: ModuleType) -> int:
    """A number that changes whenever the source of one of `modules` does (the first 7
    bytes of a SHA-256 of their files: below 2**56, an int64 constant for numba)."""
    digest = hashlib.sha256()
    for module in modules:
        digest.update(Path(module.__file__).read_bytes())
    return int.from_bytes(digest.digest()[:7], "little")


def fresh_call(dispatcher: Any, what: str, seconds: float, call: Callable[[], tuple]) -> tuple:
    """`call()` (a call of the compiled `dispatcher` whose result starts with a status),
    announced as `announced` does; when the kernel answers `STALE` (its machine code,
    from numba's cache, is older than its helpers' sources), it is compiled afresh,
    announced, and called again."""
    with announced(dispatcher, what, seconds):
        result = call()
    if result[0] == STALE:
        print(f"compiling the {what} (its sources changed since numba cached it, about {seconds:.0f} s)", file=sys.stderr, flush=True)
        dispatcher.recompile()
        result = call()
    return result
