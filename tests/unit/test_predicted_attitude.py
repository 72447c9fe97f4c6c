"""ejector.predicted_c_to_b: the carrier-to-store matrix at constant relative rate, forwards and
backwards in time (the own pylon's cut-off pose is predicted back from the step after it)."""

import numpy as np
from scipy.spatial.transform import Rotation

from storesep.release.ejector import predicted_c_to_b


def test_backwards_undoes_forwards_and_matches_the_exponential():
    rng = np.random.default_rng(5)
    for _ in range(50):
        c_to_b = Rotation.from_rotvec(rng.normal(size=3)).as_matrix()
        w = rng.normal(size=3) * 2.0  # rad/s, store axes
        tau = rng.uniform(1e-4, 0.01)
        fwd = predicted_c_to_b(c_to_b, w, tau)
        assert np.allclose(predicted_c_to_b(fwd, w, -tau), c_to_b, atol=1e-14)
        # Independent: the frame turns by exp(-skew(w) tau) (scipy's rotation vector).
        ref = Rotation.from_rotvec(-w * tau).as_matrix() @ c_to_b
        assert np.allclose(predicted_c_to_b(c_to_b, w, -tau), Rotation.from_rotvec(w * tau).as_matrix() @ c_to_b,
                           atol=1e-14)
        assert np.allclose(fwd, ref, atol=1e-14)


def test_no_rate_or_no_time_leaves_the_matrix():
    c_to_b = Rotation.from_rotvec([0.1, 0.2, 0.3]).as_matrix()
    assert np.array_equal(predicted_c_to_b(c_to_b, np.zeros(3), -0.01), c_to_b)
    assert np.array_equal(predicted_c_to_b(c_to_b, np.ones(3), 0.0), c_to_b)
