import os
import tempfile

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")
# The grid tables' cache (storesep/grid/cache.py) of this test session, in its own temporary
# folder: the tests never write into the user's cache, and every session builds the tables anew.
os.environ.setdefault("STORESEP_CACHE", tempfile.mkdtemp(prefix="storesep_test_cache_"))

from storesep.paths import reference_data  # noqa: E402


@pytest.fixture(scope="session")
def eglin_dir():
    d = reference_data("eglin")
    if not d.is_dir():
        pytest.fail(f"Eglin reference data not found at {d}")
    return d
