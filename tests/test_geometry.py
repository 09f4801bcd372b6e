"""`motionsynth.geometry`: the one Kabsch and the one swing the package uses (issue #26)."""

import numpy as np
from scipy.spatial.transform import Rotation

from motionsynth.geometry import best_rotation, kabsch, rotvec_matrices, swing


def test_kabsch_is_batched_weighted_and_never_a_reflection():
    rng = np.random.default_rng(0)
    truth = Rotation.random(40, random_state=1).as_matrix()
    rest = rng.normal(size=(40, 4, 3))
    seen = np.einsum("nij,nkj->nki", truth, rest)
    np.testing.assert_allclose(kabsch(rest, seen), truth, atol=1e-9)
    # a heavy point is matched where the others are noise; a mirrored set still gives a rotation
    noisy = seen + rng.normal(0, 0.3, seen.shape) * np.array([0, 1, 1, 1])[None, :, None]
    w = np.broadcast_to([1e6, 1.0, 1.0, 1.0], (40, 4))
    R = kabsch(rest, noisy, w)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", R, rest[:, 0]), seen[:, 0], atol=1e-4)
    np.testing.assert_allclose(np.linalg.det(kabsch(rest, -seen)), 1.0, atol=1e-9)


def test_best_rotation_falls_back_to_the_swing_where_the_vectors_are_collinear():
    rng = np.random.default_rng(2)
    ref = rng.normal(size=(10, 1, 3)) * np.array([1.0, 2.0])[None, :, None]  # two vectors on one line
    cur = rng.normal(size=(10, 1, 3)) * np.array([1.0, 2.0])[None, :, None]
    np.testing.assert_allclose(best_rotation(ref, cur), swing(ref[:, 1], cur[:, 1]), atol=1e-12)
    np.testing.assert_array_equal(best_rotation(ref[:, :0], cur[:, :0]), np.broadcast_to(np.eye(3), (10, 3, 3)))


def test_swing_opposite_and_zero_directions():
    a = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.3, 0.4, 0.0]])
    b = np.array([[0.0, -3.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 2.0]])
    R = swing(a, b)
    np.testing.assert_allclose(R[0] @ a[0], [0.0, -1.0, 0.0], atol=1e-12)
    np.testing.assert_array_equal(R[1:3], np.broadcast_to(np.eye(3), (2, 3, 3)))
    np.testing.assert_allclose(R[3] @ (a[3] / 0.5), [0.0, 0.0, 1.0], atol=1e-12)
    # in a sequence a zero direction holds the last rotation
    S = swing(a[0], np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]), sequence=True)
    np.testing.assert_array_equal(S[1], S[0])


def test_rotvec_matrices_are_scipys():
    v = np.random.default_rng(3).normal(size=(20, 3))
    np.testing.assert_allclose(rotvec_matrices(v), Rotation.from_rotvec(v).as_matrix(), atol=1e-12)
