"""MedialAxis.medial_mesh: what `medialoop medial-mesh` writes, with the solid's topology."""
import json
import os
import subprocess

import numpy as np
import pytest

CLI = os.environ.get("MEDIALOOP_CLI")
ASSETS = os.environ.get("MEDIALOOP_ASSETS")


def test_genus_two_inner_mesh_equals_cli(medialoop, tmp_path):
    path = os.path.join(ASSETS, "eight400.off")
    ax = medialoop.medial_axis(medialoop.load_mesh(path), level=3)
    mm = ax.medial_mesh()
    assert mm.topology["euler_characteristic"] == -1  # 1 - g, g = 2
    assert mm.topology["components"] == 1
    assert mm.self_intersections() == 0
    # Vertices are the axis' inner spheres at their foot points.
    feet = mm.feet
    np.testing.assert_array_equal(mm.centres, ax.inner.centres[feet])
    np.testing.assert_array_equal(mm.radii, ax.inner.radii[feet])
    out = tmp_path / "o"
    subprocess.run([CLI, "-q", "medial-mesh", path, "-l", "3", "--no-cache", "-o", str(out)], check=True)
    mm.write(str(tmp_path / "py.ma"))
    assert (tmp_path / "py.ma").read_text() == (out / "medial_inner.ma").read_text()
    j = json.load(open(out / "summary.json"))
    e = mm.envelope_error(j["medial_mesh"]["inner"]["envelope"]["sample_level"])
    assert e["hausdorff_D"] == pytest.approx(j["medial_mesh"]["inner"]["envelope"]["hausdorff_D"], rel=1e-12)


def test_simplify_keeps_topology(medialoop):
    ax = medialoop.medial_axis(medialoop.load_mesh(os.path.join(ASSETS, "bunny440.off")), level=3)
    mm = ax.medial_mesh()
    s = mm.simplify(100)
    assert len(s) == 100
    assert s.topology["euler_characteristic"] == mm.topology["euler_characteristic"] == 1
    assert s.self_intersections() == 0
    assert s.envelope_error()["hausdorff_D"] > mm.envelope_error()["hausdorff_D"]


def test_bad_arguments(medialoop, tmp_path):
    ax = medialoop.medial_axis(medialoop.load_mesh(os.path.join(ASSETS, "eight400.off")), level=2)
    with pytest.raises(ValueError, match="side"):
        ax.medial_mesh(side="middle")
    with pytest.raises(ValueError, match="prune"):
        ax.medial_mesh(prune=-1)
    mm = ax.medial_mesh()
    with pytest.raises(ValueError, match="spheres"):
        mm.simplify(-3)
    with pytest.raises(ValueError, match=r"\.ma"):
        mm.write(str(tmp_path / "x.stl"))
    with pytest.raises(ValueError, match="outer"):
        ax.medial_mesh(side="outer").envelope_error()
