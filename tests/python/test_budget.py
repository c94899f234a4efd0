"""eps_sample(triangles=N): the eps whose mesh has at most N triangles, as `medialoop sample --triangles N`."""
import numpy as np
import pytest

from conftest import asset, csv_columns, read_json, read_obj, run_cli


def test_triangle_budget_equals_cli(medialoop, tmp_path):
    n = 3000
    run_cli("sample", asset("eight400"), "-l", 2, "--triangles", n, "--no-cache", "-o", tmp_path)
    m = medialoop.load_mesh(asset("eight400"))
    smp = medialoop.eps_sample(m, triangles=n, level=2)
    j = read_json(tmp_path / "summary.json")
    assert smp.summary == j["sampling"]
    assert [list(p) for p in smp.budget_probes] == [[p["eps"], p["triangles"]] for p in j["triangle_budget"]["bisection"]]
    assert np.array_equal(smp.points, csv_columns(tmp_path / "eps_points.csv", ["x", "y", "z"]))
    v, f = read_obj(tmp_path / "eps_mesh.obj")
    assert np.array_equal(smp.triangles, f)
    # At most N triangles, and the nearest count the fit found.
    assert smp.triangles.shape[0] <= n
    assert smp.triangles.shape[0] == max(t for _, t in smp.budget_probes if t <= n)
    assert 0 < smp.summary["eps"] <= 1
    assert {k: x for k, x in smp.parameters.items()} == {k: x for k, x in j["parameters"].items() if k != "mesh"}


def test_bad_budget(medialoop):
    m = medialoop.load_mesh(asset("eight400"))
    with pytest.raises(ValueError, match="force=True"):
        medialoop.eps_sample(m, triangles=10**8, level=1)
    with pytest.raises(ValueError, match="triangles"):
        medialoop.eps_sample(m, triangles=-3, level=1)
