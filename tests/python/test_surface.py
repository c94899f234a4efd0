"""LimitSurface: evaluate and tessellate, against `medialoop tessellate` and the calculus."""
import numpy as np
import pytest

from conftest import asset, read_obj, run_cli


@pytest.fixture(scope="module")
def hand(medialoop):
    return medialoop.load_mesh(asset("hand480"))


@pytest.mark.parametrize("evaluator", ["bfr", "exact"])
@pytest.mark.parametrize("level", [1, 5])
def test_tessellate_equals_cli(medialoop, hand, evaluator, level, tmp_path):
    s = medialoop.LimitSurface(hand, evaluator=evaluator)
    V, F = s.tessellate(level)
    obj = tmp_path / "t.obj"
    run_cli("tessellate", asset("hand480"), "-l", level, "--evaluator", evaluator, "-o", obj)
    v, f = read_obj(obj)
    assert V.dtype == np.float64 and V.flags["C_CONTIGUOUS"] and F.dtype == np.int32
    assert np.array_equal(V, v) and np.array_equal(F, f)   # to the last bit (17 digits in the OBJ)
    st = hand.statistics
    assert V.shape == (st["vertices"] + st["edges"] * (level - 1) + st["faces"] * (level - 1) * (level - 2) // 2, 3)
    assert F.shape == (st["faces"] * level * level, 3)
    # Closed and oriented: every directed edge once, its reverse once.
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    assert len({tuple(x) for x in e}) == len(e)
    assert {tuple(x) for x in e} == {tuple(x) for x in e[:, ::-1]}
    # Outward: positive enclosed volume (divergence theorem).
    vol = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6
    assert vol > 0


def test_evaluate_and_derivatives(medialoop, hand):
    s = medialoop.LimitSurface(hand, evaluator="exact")
    assert s.num_patches == hand.statistics["faces"]
    rng = np.random.default_rng(1)
    n = 200
    face = rng.integers(0, s.num_patches, n)
    u, v = rng.uniform(0.05, 0.45, n), rng.uniform(0.05, 0.45, n)
    p = s.evaluate(face, u, v)
    assert p.shape == (n, 3) and p.dtype == np.float64
    d = s.evaluate(face, u, v, derivatives=True)
    assert np.array_equal(d["position"], p)
    # Central differences agree with the first and second derivatives.
    h = 1e-5
    du = (s.evaluate(face, u + h, v) - s.evaluate(face, u - h, v)) / (2 * h)
    dv = (s.evaluate(face, u, v + h) - s.evaluate(face, u, v - h)) / (2 * h)
    scale = np.abs(d["du"]).max()
    assert np.abs(du - d["du"]).max() < 1e-6 * scale and np.abs(dv - d["dv"]).max() < 1e-6 * scale
    h = 1e-4
    duu = (s.evaluate(face, u + h, v) - 2 * p + s.evaluate(face, u - h, v)) / h**2
    assert np.abs(duu - d["duu"]).max() < 1e-3 * np.abs(d["duu"]).max()
    # Unit normals along du x dv.
    nrm = np.cross(d["du"], d["dv"])
    nrm /= np.linalg.norm(nrm, axis=1)[:, None]
    assert np.allclose(d["normal"], nrm, atol=1e-12)


def test_evaluate_at_corners_is_the_tessellation_vertex(medialoop, hand):
    s = medialoop.LimitSurface(hand)
    V, _ = s.tessellate(1)
    F = hand.faces
    k = np.arange(F.shape[0])
    D = hand.diameter
    # Corner i of face k at (0,0), (1,0), (0,1): the limit point of control vertex F[k, i].
    for i, (u, v) in enumerate([(0, 0), (1, 0), (0, 1)]):
        p = s.evaluate(k, np.full(k.shape, u, float), np.full(k.shape, v, float))
        assert np.abs(p - V[F[:, i]]).max() < 1e-12 * D


def test_evaluators_agree_on_regular_patches(medialoop, hand):
    bfr, exact = medialoop.LimitSurface(hand, "bfr"), medialoop.LimitSurface(hand, "exact")
    valence = np.bincount(hand.faces.ravel())
    regular = np.flatnonzero((valence[hand.faces] == 6).all(axis=1))
    assert len(regular) > 10
    u = np.full(regular.shape, 0.3)
    # Away from EVs both are the quartic box spline: equal up to rounding.
    assert np.abs(bfr.evaluate(regular, u, u) - exact.evaluate(regular, u, u)).max() < 1e-12 * hand.diameter


def test_bad_queries(medialoop, hand):
    s = medialoop.LimitSurface(hand)
    with pytest.raises(ValueError, match="out of range"):
        s.evaluate([hand.faces.shape[0]], [0.1], [0.1])
    with pytest.raises(ValueError, match="outside the patch domain"):
        s.evaluate([0], [0.7], [0.7])
    with pytest.raises(ValueError, match="entries"):
        s.evaluate([0, 1], [0.1], [0.1])
    with pytest.raises(ValueError, match="tessellation level"):
        s.tessellate(0)
    with pytest.raises(ValueError, match="bfr"):
        medialoop.LimitSurface(hand, evaluator="cubic")
