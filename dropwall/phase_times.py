"""Wall time spent per phase of a run (neighbour search, each physics term, integration, diagnostics,
output), accumulated with perf_counter; a few hundred nanoseconds per phase and step."""
import time
from contextlib import contextmanager


class PhaseTimes:
    """``seconds[name]`` (s) and ``calls[name]`` summed over every ``with times("name"):`` block."""

    def __init__(self, seconds=None, calls=None):
        self.seconds = dict(seconds or {})
        self.calls = dict(calls or {})

    @contextmanager
    def __call__(self, name):
        start = time.perf_counter()
        try:
            yield
        finally:
            self.seconds[name] = self.seconds.get(name, 0.0) + time.perf_counter() - start
            self.calls[name] = self.calls.get(name, 0) + 1
