"""Shared fixtures of the Python module's tests: the bundled meshes, and the CLI of the same
build tree (MEDIALOOP_CLI, set by ctest) run into temporary folders for comparison."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

ASSETS = pathlib.Path(os.environ.get("MEDIALOOP_ASSETS", pathlib.Path(__file__).resolve().parents[2] / "assets"))
CLI = os.environ.get("MEDIALOOP_CLI", "")
MESHES = sorted(p.stem for p in ASSETS.glob("*.off"))


def asset(name):
    return str(ASSETS / (name + ".off"))


def run_cli(*args, check=True):
    """Runs the medialoop CLI; returns the CompletedProcess (stdout, stderr as text)."""
    if not CLI:
        pytest.skip("MEDIALOOP_CLI is not set (ctest sets it)")
    r = subprocess.run([CLI, "-q", *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"medialoop {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
    return r


def cli_error(*args):
    """The one-line message of a CLI run that fails with exit code 2 ('medialoop: error: MSG')."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 2, (r.returncode, r.stderr)
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith("medialoop: error: "), line
    return line[len("medialoop: error: "):]


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv(path):
    """A CSV of the CLI as (header, rows of strings); numbers are written with 17 digits."""
    with open(path) as f:
        lines = f.read().splitlines()
    header = lines[0].split(",")
    return header, [l.split(",") for l in lines[1:]]


def csv_columns(path, names, dtype=float):
    header, rows = read_csv(path)
    idx = [header.index(n) for n in names]
    return np.array([[dtype(r[i]) for i in idx] for r in rows])


def read_obj(path):
    """Vertices (n, 3) and triangles (k, 3, 0-based) of an OBJ the CLI wrote."""
    v, f = [], []
    with open(path) as fh:
        for line in fh:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                v.append([float(x) for x in t[1:4]])
            elif t[0] == "f":
                f.append([int(x.split("/")[0]) - 1 for x in t[1:4]])
    return np.array(v, dtype=np.float64).reshape(-1, 3), np.array(f, dtype=np.int64).reshape(-1, 3)


@pytest.fixture(scope="session")
def medialoop():
    import medialoop as ml
    return ml
