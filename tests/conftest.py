import os
import sys
from pathlib import Path

import pytest
from hypothesis import settings

# the same examples on every run: a property test that fails, fails every time, and a
# clean run does not depend on what a random search happened to try
settings.register_profile("repeatable", derandomize=True)
settings.load_profile("repeatable")

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
if "PYTEST_XDIST_WORKER" in os.environ:
    # the workers share the cores already: a round on every core in each of them would
    # oversubscribe them, and OpenMP's waiting threads spin
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).parent))


def pytest_configure(config):
    """Compile and cache the array engine's kernels once, before the workers start."""
    if "PYTEST_XDIST_WORKER" not in os.environ:
        from sim.engine import warm_up

        warm_up()


@pytest.fixture(params=["objects", "arrays"])
def either_engine(request, monkeypatch):
    """Hand-driven tests run on the object controller and on the array engine's robot."""
    import harness

    monkeypatch.setattr(harness, "KIND", request.param)
    return request.param
