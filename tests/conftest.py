"""Test configuration: hypothesis profiles (derandomized in CI, so a landing never hangs on luck)."""

import os

from hypothesis import HealthCheck, settings

# One BLAS thread per test worker: the workers already use every core, and a stiff solver's LU
# on threads of its own would only contend with them.
for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")


settings.register_profile(
    "default", max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.register_profile(
    "ci",
    max_examples=100,
    deadline=None,
    derandomize=True,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "thorough", max_examples=1000, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile("ci" if os.environ.get("CI") else os.environ.get("HYPOTHESIS_PROFILE", "default"))


# --------------------------------------------------------------------------- one verification
import fcntl  # noqa: E402
import pickle  # noqa: E402

import pytest  # noqa: E402


@pytest.fixture(scope="session")
def outcomes(tmp_path_factory):
    """Every record verified once for the whole run (``document.verify_all``), shared by the xdist
    workers through a file: the first to get the lock verifies on both cores, the others wait and
    read. The registry's per-record tests and the document's build read it, instead of each
    verifying the registry again."""
    from morphosym.verification import verify_all

    # this run's folder: under xdist the workers' basetemps share their parent (pytest-N), without it
    # the basetemp is pytest-N itself (its parent is shared by every run, and held a stale file)
    base = tmp_path_factory.getbasetemp()
    root = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
    with open(root / "outcomes.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        path = root / "outcomes.pkl"
        if path.exists():
            return pickle.loads(path.read_bytes())
        result = verify_all(2)
        path.write_bytes(pickle.dumps(result))
        return result
