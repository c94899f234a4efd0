"""medial_axis and lfs: equal to what `medialoop axis` writes, and geometrically sound."""
import numpy as np
import pytest

from conftest import asset, csv_columns, read_csv, read_json, read_obj, run_cli

AXIS_MESHES = ["hand480", "bunny440"]


@pytest.fixture(scope="module", params=AXIS_MESHES)
def case(request, medialoop, tmp_path_factory):
    name = request.param
    out = tmp_path_factory.mktemp("axis_" + name)
    run_cli("axis", asset(name), "-l", 4, "--no-cache", "-o", out)
    m = medialoop.load_mesh(asset(name))
    ax = medialoop.medial_axis(m, level=4)
    return name, m, ax, out


def test_spheres_equal_cli(medialoop, case):
    name, m, ax, out = case
    for side in ["inner", "outer"]:
        s = getattr(ax, side)
        csv = out / f"spheres_{side}.csv"
        n = len(s)
        assert s.centres.shape == (n, 3) and s.centres.dtype == np.float64 and s.centres.flags["C_CONTIGUOUS"]
        assert s.radii.shape == (n,) and s.feet.shape == (n, 3) and s.status.shape == (n,)
        assert s.status.dtype == np.int8
        # To the last bit: the CSV has 17 significant digits.
        assert np.array_equal(s.feet, csv_columns(csv, ["fx", "fy", "fz"]))
        assert np.array_equal(s.centres, csv_columns(csv, ["cx", "cy", "cz"]))
        assert np.array_equal(s.radii, csv_columns(csv, ["r"])[:, 0])
        assert np.array_equal(s.touch, csv_columns(csv, ["tx", "ty", "tz"]))
        header, rows = read_csv(csv)
        status = [r[header.index("status")] for r in rows]
        assert [medialoop.STATUS_NAMES[k] for k in s.status] == status
        V, F = s.soup
        v, f = read_obj(out / f"ma_{side}.obj")
        assert np.array_equal(V, v) and np.array_equal(F, f)
        assert not V.flags["WRITEABLE"] and V.flags["C_CONTIGUOUS"] and F.dtype == np.int32


def test_summary_equals_cli(case):
    name, m, ax, out = case
    j = read_json(out / "summary.json")
    cli = j["medial_axis"]
    assert ax.summary["tau_mesh"] == cli["tau_mesh"]
    for side in ["inner", "outer"]:
        for key in ["spheres", "status", "triangles", "triangles_left_out_unbounded"]:
            assert ax.summary[side][key] == cli[side][key], (side, key)
    assert ax.feet.shape[0] == j["foot_points"]
    for key, value in j["parameters"].items():
        if key != "mesh":
            assert ax.parameters[key] == value, key
    for key in ["eta", "eta_uniform", "rounds", "patches_refined", "added_foot_points"]:
        assert ax.lfs_error[key] == j["lfs_error"][key], key


def test_spheres_are_tangent_and_inside(medialoop, case):
    name, m, ax, out = case
    D = m.diameter
    tau = ax.tau_mesh
    assert tau == pytest.approx(D * 1e-6)
    for side, sign in [("inner", -1), ("outer", 1)]:
        s = getattr(ax, side)
        bounded = s.status != medialoop.STATUS_NAMES.index("unbounded")
        # Tangent at the foot point: the centre lies at distance r from it.
        dist = np.linalg.norm(s.centres - s.feet, axis=1)
        assert np.allclose(dist[bounded], s.radii[bounded], rtol=1e-9, atol=1e-12 * D)
        # Empty: no foot point of the surface lies inside any bounded sphere (up to 10 tau).
        for i in np.flatnonzero(bounded)[::25]:
            d = np.linalg.norm(s.feet - s.centres[i], axis=1)
            assert d.min() >= s.radii[i] - 10 * tau
    # The inner spheres of a closed surface are bounded; outer ones of its convex parts are not.
    assert (ax.inner.status != medialoop.STATUS_NAMES.index("unbounded")).all()
    assert (ax.outer.status == medialoop.STATUS_NAMES.index("unbounded")).any()
    assert (ax.inner.radii > 0).all() and (ax.inner.radii < D).all()


def test_lfs(medialoop, case):
    name, m, ax, out = case
    D = m.diameter
    feet = ax.feet
    lfs = ax.lfs(feet)
    assert lfs.shape == (feet.shape[0],) and lfs.dtype == np.float64
    assert (lfs >= 0).all() and lfs.max() < D
    # lfs(f) is at most the distance to any soup vertex in use, e.g. its own inner sphere's
    # centre (distance r), divided by 1 + eta.
    V, F = ax.inner.soup
    used = np.zeros(V.shape[0], bool)
    used[F.ravel()] = True
    n = feet.shape[0]
    own = used[:n]
    assert own.mean() > 0.9
    assert (lfs[own] <= ax.inner.radii[own] * (1 + 1e-12)).all()
    # On the medial axis lfs is 0.
    assert np.abs(ax.lfs(V[F[:, 0]])).max() < 1e-12 * D
    # Soup sides: -1 inner, +1 outer; lfs is 1-Lipschitz (distance / (1 + eta)).
    l2, side = ax.lfs(feet, return_side=True)
    assert np.array_equal(l2, lfs) and side.dtype == np.int8 and set(np.unique(side)) <= {-1, 1}
    rng = np.random.default_rng(0)
    q = feet[:50] + rng.normal(scale=1e-3 * D, size=(50, 3))
    assert (np.abs(ax.lfs(q) - lfs[:50]) <= np.linalg.norm(q - feet[:50], axis=1) * (1 + 1e-12)).all()


def test_threads_and_progress_give_the_same_result(medialoop):
    m = medialoop.load_mesh(asset("eight400"))
    seen = []
    a = medialoop.medial_axis(m, level=2, threads=1, progress=lambda stage, f: seen.append((stage, f)))
    b = medialoop.medial_axis(m, level=2)
    assert np.array_equal(a.inner.centres, b.inner.centres) and np.array_equal(a.outer.radii, b.outer.radii)
    stages = [s for s, _ in seen]
    assert "medial spheres" in stages
    for stage in set(stages):
        f = [x for s, x in seen if s == stage]
        assert all(0 <= x <= 1 for x in f) and f == sorted(f)


def test_keyboard_interrupt_cancels_the_stage(medialoop):
    m = medialoop.load_mesh(asset("knot640"))
    calls = []

    def progress(stage, fraction):
        calls.append(stage)
        if stage == "medial spheres" and fraction > 0.05:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        medialoop.medial_axis(m, level=8, progress=progress)
    assert "medial spheres" in calls
    # Any other exception from the callback stops the stage too and comes through unchanged.
    def bad(stage, fraction):
        raise RuntimeError("from the callback")
    with pytest.raises(RuntimeError, match="from the callback"):
        medialoop.medial_axis(m, level=8, progress=bad)
    # The mesh stays usable afterwards.
    assert medialoop.medial_axis(m, level=1).feet.shape[0] == m.statistics["vertices"]


def test_bad_parameters(medialoop, tmp_path):
    m = medialoop.load_mesh(asset("eight400"))
    with pytest.raises(ValueError) as e:
        medialoop.medial_axis(m, level=0)
    assert "foot-point tessellation level l must be in [1, 128], got 0" in str(e.value)
    with pytest.raises(ValueError) as e:
        medialoop.medial_axis(m, tol_exp=99)
    assert "tolerance exponent m" in str(e.value)
    with pytest.raises(ValueError, match="unknown medial-axis method 'voronoi'"):
        medialoop.medial_axis(m, method="voronoi")
    # Core's range messages are the CLI's for the options it checks itself (here --lfs-error-target).
    with pytest.raises(ValueError) as e:
        medialoop.medial_axis(m, lfs_error_target=2)
    assert "the lfs error target must be in [0, 1), got 2" in str(e.value)
    with pytest.raises(ValueError, match="force=True"):
        medialoop.medial_axis(m, level=128)
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        medialoop.medial_axis(m, level=1).lfs(np.zeros((3, 2)))
    with pytest.raises(ValueError):
        medialoop.medial_axis(m, threads=-1)


def test_ctrl_c_stops_a_running_stage(medialoop):
    """A real SIGINT, without a progress callback: the stage stops within a progress step."""
    import os
    import signal
    import subprocess
    import sys
    import time
    code = (
        "import signal, sys, time\n"
        "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
        "import medialoop\n"
        "m = medialoop.load_mesh(sys.argv[1])\n"
        "print('ready', flush=True)\n"
        "t = time.time()\n"
        "try:\n"
        "    medialoop.medial_axis(m, level=16)\n"
        "    print('finished', flush=True)\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted after %.1f s' % (time.time() - t), flush=True)\n"
        "print(medialoop.medial_axis(m, level=1).feet.shape[0])\n"
    )
    p = subprocess.Popen([sys.executable, "-c", code, asset("knot640")], stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    assert p.stdout.readline().strip() == "ready"
    time.sleep(2)  # well inside the 30 s the whole axis takes
    t = time.time()
    p.send_signal(signal.SIGINT)
    out = p.communicate(timeout=60)[0]
    assert "interrupted after" in out, out
    assert time.time() - t < 10
    # Afterwards the same mesh computes again (its prepared surface survived).
    assert out.strip().splitlines()[-1] == str(medialoop.load_mesh(asset("knot640")).statistics["vertices"])


def test_the_gil_is_released_while_computing(medialoop):
    import threading
    import time
    m = medialoop.load_mesh(asset("eight400"))
    medialoop.LimitSurface(m)  # warm up
    ticks, done = [], threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.time())
            time.sleep(0.005)

    th = threading.Thread(target=tick)
    th.start()
    t = time.time()
    medialoop.medial_axis(m, level=3)
    elapsed = time.time() - t
    done.set()
    th.join()
    # Another Python thread ran all along (at most one tick per 5 ms).
    assert elapsed > 0.2 and len([x for x in ticks if x <= t + elapsed]) > elapsed / 0.005 / 4


def test_a_mesh_from_arrays_gives_the_same_axis(medialoop):
    f = medialoop.load_mesh(asset("eight400"))
    a = medialoop.ControlMesh(f.vertices, f.faces)
    x, y = medialoop.medial_axis(f, level=2), medialoop.medial_axis(a, level=2)
    for side in ["inner", "outer"]:
        assert np.array_equal(getattr(x, side).centres, getattr(y, side).centres)
        assert np.array_equal(getattr(x, side).soup[1], getattr(y, side).soup[1])
    assert np.array_equal(x.lfs(x.feet), y.lfs(x.feet))
