"""load_mesh, ControlMesh, validate, extraordinary: the same verdicts as `medialoop validate`."""
import numpy as np
import pytest

from conftest import MESHES, asset, cli_error, read_json, run_cli


def test_bundled_meshes_are_there():
    assert {"hand480", "bunny440", "eight400", "elephant560", "knot640"} <= set(MESHES)


@pytest.mark.parametrize("name", MESHES)
def test_validate_equals_cli(medialoop, name, tmp_path):
    m = medialoop.load_mesh(asset(name))
    out = tmp_path / "v.json"
    r = run_cli("--json", "validate", asset(name))
    out.write_text(r.stdout)
    cli = read_json(out)
    # The whole summary, numbers to the last bit (JSON's shortest round-trip doubles).
    assert m.validate() == cli
    s = m.statistics
    # Euler: V - E + F = 2 - 2 genus; a closed triangle mesh has 3F = 2E.
    assert s["vertices"] - s["edges"] + s["faces"] == 2 - 2 * s["genus"]
    assert 3 * s["faces"] == 2 * s["edges"]
    assert m.vertices.shape == (s["vertices"], 3) and m.vertices.dtype == np.float64
    assert m.faces.shape == (s["faces"], 3) and m.faces.dtype == np.int32
    assert m.vertices.flags["C_CONTIGUOUS"] and not m.vertices.flags["WRITEABLE"]
    # D is the bounding-box diagonal of the vertices.
    assert s["diameter"] == pytest.approx(np.linalg.norm(m.vertices.max(0) - m.vertices.min(0)), rel=1e-15)
    assert sum(s["valence_histogram"].values()) == s["vertices"]


@pytest.mark.parametrize("name", MESHES)
def test_extraordinary(medialoop, name):
    m = medialoop.load_mesh(asset(name))
    ev = m.extraordinary
    s = m.statistics
    assert len(ev) == s["extraordinary_vertices"]
    valence = np.bincount(m.faces.ravel(), minlength=s["vertices"])  # faces per vertex
    for e in ev:
        assert e["valence"] == valence[e["vertex"]] != 6
        n = e["valence"]
        # Loop's subdominant eigenvalue and second Fourier mode.
        assert e["lambda1"] == pytest.approx(3 / 8 + np.cos(2 * np.pi / n) / 4, abs=1e-15)
        assert e["mu"] == pytest.approx(3 / 8 + np.cos(4 * np.pi / n) / 4, abs=1e-15)
        # Singular (unbounded curvature) exactly for valence 3 and >= 7, where alpha < 2.
        assert e["singular"] == (n == 3 or n >= 7) == (e["alpha"] < 2)
    assert [e["vertex"] for e in ev] == sorted(e["vertex"] for e in ev)
    assert np.count_nonzero(valence != 6) == len(ev)


def test_arrays_give_the_same_mesh(medialoop):
    m = medialoop.load_mesh(asset("hand480"))
    a = medialoop.ControlMesh(m.vertices, m.faces)
    assert np.array_equal(a.vertices, m.vertices) and np.array_equal(a.faces, m.faces)
    assert a.statistics == m.statistics and a.source == "<arrays>"
    # Any array-like is converted: lists of lists, int64 faces, float32 vertices.
    b = medialoop.ControlMesh(m.vertices.tolist(), m.faces.astype(np.int64).tolist())
    assert np.array_equal(b.vertices, m.vertices)


def tetrahedron():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return v, f


def test_tetrahedron(medialoop):
    v, f = tetrahedron()
    m = medialoop.ControlMesh(v, f)
    assert m.statistics["genus"] == 0 and m.statistics["volume"] == pytest.approx(1 / 6)
    # Every vertex has valence 3: four singular EVs.
    assert [e["valence"] for e in m.extraordinary] == [3, 3, 3, 3]
    # An inside-out tetrahedron is repaired (flipped), with a warning.
    r = medialoop.ControlMesh(v, f[:, ::-1])
    assert r.statistics["volume"] == pytest.approx(1 / 6) and r.warnings


def test_bad_input_raises_value_error_with_cli_message(medialoop, tmp_path):
    missing = tmp_path / "missing.off"
    with pytest.raises(ValueError) as e:
        medialoop.load_mesh(missing)
    assert str(e.value) == cli_error("validate", missing)
    # An open mesh: the tetrahedron without a face, as a file for the CLI.
    v, f = tetrahedron()
    off = tmp_path / "open.off"
    off.write_text("OFF\n4 3 0\n" + "".join("%g %g %g\n" % tuple(p) for p in v) +
                   "".join("3 %d %d %d\n" % tuple(t) for t in f[:3]))
    with pytest.raises(ValueError) as e:
        medialoop.ControlMesh(v, f[:3])
    assert str(e.value) == cli_error("validate", off)
    with pytest.raises(ValueError) as e2:
        medialoop.load_mesh(off)
    assert str(e2.value) == str(e.value)


@pytest.mark.parametrize("vertices,faces", [
    (np.zeros((4, 2)), [[0, 1, 2]]),                     # not (n, 3)
    (np.zeros(12), [[0, 1, 2]]),                         # 1-d
    (np.eye(4)[:, :3], [[0, 1, 2, 3]]),                  # quads
    (np.eye(4)[:, :3], [[0, 1, 7], [0, 1, 2]]),          # index out of range
    (np.eye(4)[:, :3], [[0, 1, -1]]),                    # negative index
    (np.array([[np.nan, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]), [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]),
    (np.eye(4)[:, :3], np.zeros((0, 3), dtype=int)),     # no faces
])
def test_bad_arrays(medialoop, vertices, faces):
    with pytest.raises(ValueError):
        medialoop.ControlMesh(vertices, faces)


def test_help_reads_like_the_command_list(medialoop):
    doc = medialoop.__doc__
    for word in ["load_mesh", "LimitSurface", "medial_axis", "eps_sample", "remesh", "ValueError", "threads"]:
        assert word in doc
    for f in [medialoop.load_mesh, medialoop.medial_axis, medialoop.eps_sample, medialoop.remesh,
              medialoop.ControlMesh.validate, medialoop.LimitSurface.evaluate, medialoop.LimitSurface.tessellate,
              medialoop.MedialAxis.lfs]:
        assert f.__doc__ and len(f.__doc__) > 80, f
