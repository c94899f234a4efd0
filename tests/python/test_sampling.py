"""eps_sample and remesh: equal to `medialoop sample` / `medialoop remesh`, closed meshes on the surface."""
import numpy as np
import pytest

from conftest import asset, csv_columns, read_json, read_obj, run_cli

EPS = 0.5


@pytest.fixture(scope="module")
def hand(medialoop):
    m = medialoop.load_mesh(asset("hand480"))
    return m, medialoop.medial_axis(m, level=4)


def closed_oriented(F):
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    directed = {tuple(x) for x in e}
    return len(directed) == len(e) and directed == {tuple(x) for x in e[:, ::-1]}


def test_eps_sample_equals_cli(medialoop, hand, tmp_path):
    m, ax = hand
    run_cli("sample", asset("hand480"), "-l", 4, "-e", EPS, "--no-cache", "-o", tmp_path)
    smp = medialoop.eps_sample(m, eps=EPS, axis=ax)
    n = smp.points.shape[0]
    assert smp.points.dtype == np.float64 and smp.points.flags["C_CONTIGUOUS"]
    assert smp.triangles.shape[1] == 3 and smp.triangles.dtype == np.int32
    assert smp.depth.shape == (n,) and smp.lfs.shape == (n,) and smp.uv.shape == (n, 2)
    csv = tmp_path / "eps_points.csv"
    assert np.array_equal(smp.points, csv_columns(csv, ["x", "y", "z"]))
    assert np.array_equal(smp.uv, csv_columns(csv, ["u", "v"]))
    assert np.array_equal(smp.lfs, csv_columns(csv, ["lfs"])[:, 0])
    assert np.array_equal(smp.depth, csv_columns(csv, ["depth"], int)[:, 0])
    assert np.array_equal(smp.patch, csv_columns(csv, ["patch"], int)[:, 0])
    v, f = read_obj(tmp_path / "eps_mesh.obj")
    assert np.array_equal(smp.triangles, f) and np.array_equal(smp.points, v)
    assert smp.summary == read_json(tmp_path / "summary.json")["sampling"]
    # Geometry: a closed, oriented triangulation of points on the limit surface, control
    # vertices' limit points first (depth 0), lfs as the axis measures it.
    assert closed_oriented(smp.triangles)
    s = medialoop.LimitSurface(m)
    on = s.evaluate(smp.patch, smp.uv[:, 0], smp.uv[:, 1])
    assert np.abs(on - smp.points).max() < 1e-12 * m.diameter
    assert np.array_equal(smp.lfs, ax.lfs(smp.points))
    assert (smp.depth[: m.statistics["vertices"]] == 0).all()
    assert smp.summary["samples"] == n and smp.summary["eps"] == EPS


def test_smaller_eps_needs_more_samples(medialoop, hand):
    m, ax = hand
    a = medialoop.eps_sample(m, eps=1.0, axis=ax)
    b = medialoop.eps_sample(m, eps=0.7, axis=ax)
    assert a.points.shape[0] < b.points.shape[0]
    assert a.summary["max_depth"] <= b.summary["max_depth"]


def test_remesh_equals_cli(medialoop, hand, tmp_path):
    m, ax = hand
    run_cli("remesh", asset("hand480"), "-l", 4, "-e", EPS, "--analysis-level", 0, "--no-cache", "-o", tmp_path)
    r = medialoop.remesh(m, eps=EPS, axis=ax)
    v, f = read_obj(tmp_path / "remesh.obj")
    assert np.array_equal(r.points, v) and np.array_equal(r.triangles, f)
    j = read_json(tmp_path / "summary.json")
    cli = {k: x for k, x in j["remesh"].items() if k != "seconds"}
    assert r.summary == cli
    for key in ["certified", "violations", "undecided", "sub_patches_certified", "rounds"]:
        assert r.certificate[key] == j["certificate"][key], key
    assert r.summary["closed"] and r.summary["manifold"] and r.summary["outward"]
    assert closed_oriented(r.triangles)
    assert r.summary["min_angle_deg"] > 1


def test_bad_sampling_parameters(medialoop, hand):
    m, ax = hand
    with pytest.raises(ValueError, match=r"eps"):
        medialoop.eps_sample(m, eps=0, axis=ax)
    with pytest.raises(ValueError, match=r"eps"):
        medialoop.eps_sample(m, eps=1.5, axis=ax)
    with pytest.raises(ValueError, match="criterion|tight"):
        medialoop.eps_sample(m, criterion="loose", axis=ax)
    with pytest.raises(ValueError, match="delta"):
        medialoop.eps_sample(m, delta=-1, axis=ax)
    other = medialoop.load_mesh(asset("hand480"))
    with pytest.raises(ValueError, match="another ControlMesh"):
        medialoop.eps_sample(other, axis=ax)
    with pytest.raises(ValueError, match="facet_angle"):
        medialoop.remesh(m, facet_angle=45, axis=ax)
    # A size far beyond the limit is refused before sampling.
    with pytest.raises(ValueError, match="force=True"):
        medialoop.eps_sample(m, eps=0.001, axis=ax)
