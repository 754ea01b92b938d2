"""olsa.evaluate against olsa_evaluate: the same figures for the same cloud and mesh."""
import numpy as np
import pytest

import olsa
from olsa_testing import (EVALUATE, RECONSTRUCT, read_binary_ply, read_json, run_tool, samp54, shipped,
                          without_times)

FILE_KEYS = {"cloud", "mesh", "load_cloud_ms", "load_mesh_ms"}


@pytest.fixture(scope="module")
def tile_mesh(tmp_path_factory):
    mesh = str(tmp_path_factory.mktemp("mesh") / "samp54.ply")
    run_tool(RECONSTRUCT, shipped("share/samp54.txt"), mesh, "-vertices", "80", "-iterations", "100000", "-quiet")
    return mesh


def evaluate_report(tmp_path, cloud, mesh, *args):
    report = str(tmp_path / "eval.json")
    run_tool(EVALUATE, cloud, mesh, *args, "-report", report, "-quiet")
    return without_times({k: v for k, v in read_json(report).items() if k not in FILE_KEYS})


def test_equals_olsa_evaluate_on_a_float64_mesh(tmp_path, tile_mesh):
    vertices, triangles = read_binary_ply(tile_mesh)
    assert vertices.dtype == np.float64
    report = olsa.evaluate(samp54(), vertices, triangles)
    assert without_times(report) == evaluate_report(tmp_path, shipped("share/samp54.txt"), tile_mesh)
    for key in ("rms_cloud_to_mesh", "max_cloud_to_mesh", "rms_mesh_to_cloud", "max_mesh_to_cloud", "two_sided_rms",
                "median_spacing", "hausdorff"):
        assert report[key] > 0.0


def test_equals_olsa_evaluate_on_a_float32_mesh_with_options(tmp_path):
    mesh = str(tmp_path / "bunny.ply")
    run_tool(RECONSTRUCT, shipped("share/bun045.ply"), mesh, "-vertices", "100", "-iterations", "50000", "-quiet")
    vertices, triangles = read_binary_ply(mesh)
    assert vertices.dtype == np.float32
    cloud = shipped("share/bun045.ply")
    points = olsa_points_of_bun045()
    report = olsa.evaluate(points, vertices, triangles, samples=5000, seed=3, plane="lsq")
    assert without_times(report) == evaluate_report(tmp_path, cloud, mesh, "-samples", "5000", "-seed", "3",
                                                    "-plane", "lsq")


def olsa_points_of_bun045():
    """share/bun045.ply's vertices as the loader reads an ASCII PLY: the text parsed as double."""
    with open(shipped("share/bun045.ply"), encoding="ascii") as f:
        lines = f.read().splitlines()
    count = next(int(l.split()[2]) for l in lines if l.startswith("element vertex"))
    start = lines.index("end_header") + 1
    return np.array([[float(w) for w in l.split()[:3]] for l in lines[start:start + count]], dtype=np.float64)


def test_agrees_with_the_reconstruct_report():
    points = samp54()
    vertices, triangles, report = olsa.reconstruct(points, vertices=80, iterations=100000)
    assert report["float64"]
    evaluated = olsa.evaluate(points, vertices, triangles)
    for key in ("rms_cloud_to_mesh", "max_cloud_to_mesh", "rms_mesh_to_cloud", "max_mesh_to_cloud", "two_sided_rms",
                "median_spacing", "diagonal", "hausdorff"):
        assert evaluated[key] == report[key], key


def test_bad_input_raises(tile_mesh):
    vertices, triangles = read_binary_ply(tile_mesh)
    with pytest.raises(ValueError, match="integer vertex indices"):
        olsa.evaluate(samp54(), vertices, triangles.astype(float))
    with pytest.raises(ValueError, match=r"vertices must be an \(N, 3\) array"):
        olsa.evaluate(samp54(), vertices[:, :2], triangles)
    with pytest.raises(ValueError, match="olsa: "):
        olsa.evaluate(samp54(), vertices, triangles + len(vertices))
    with pytest.raises(ValueError, match="-samples needs an integer >= 0, got '-1'"):
        olsa.evaluate(samp54(), vertices, triangles, samples=-1)
