"""olsa.reconstruct against olsa_reconstruct: the same mesh and report, bit for bit."""
import os
import subprocess
import threading

import numpy as np
import pytest

import olsa
from olsa_testing import (RECONSTRUCT, read_binary_ply, read_json, run_tool, samp54, shipped, without_times)

# Short runs: the comparison is exact at any length.
FAST = {"vertices": 100, "iterations": 100000, "seed": 7}
FILE_KEYS = {"input", "output", "load_ms", "save_ms"}


def tool_args(options):
    args = []
    for key, value in options.items():
        args += ["-" + key, ",".join(map(str, value)) if isinstance(value, (list, tuple)) else str(value)]
    return args


def tool_run(cloud_path, tmp_path, options):
    mesh, report = str(tmp_path / "mesh.ply"), str(tmp_path / "report.json")
    run_tool(RECONSTRUCT, cloud_path, mesh, *tool_args(options), "-report", report, "-quiet")
    if "levels" in options:  # one file a level, <stem>_<V>.ply: the finest
        mesh = str(tmp_path / "mesh_{}.ply".format(options["levels"][-1]))
    vertices, triangles = read_binary_ply(mesh)
    return vertices, triangles, read_json(report)


def assert_same_as_tool(points, cloud_path, tmp_path, options):
    vertices, triangles, report = olsa.reconstruct(points, **options)
    file_vertices, file_triangles, file_report = tool_run(cloud_path, tmp_path, options)
    # The tool writes float32 unless report["float64"]: the binding's doubles rounded as it rounds them.
    assert file_vertices.dtype == (np.float64 if report["float64"] else np.float32)
    assert vertices.astype(file_vertices.dtype).tobytes() == file_vertices.tobytes()
    assert np.array_equal(triangles, file_triangles)
    expected = without_times({k: v for k, v in file_report.items() if k not in FILE_KEYS})
    assert without_times({k: v for k, v in report.items() if k != "level_meshes"}) == expected
    return vertices, triangles, report


def test_utm_tile_equals_the_tool_bit_for_bit(tmp_path):
    vertices, triangles, report = assert_same_as_tool(samp54(), shipped("share/samp54.txt"), tmp_path, FAST)
    assert report["float64"]  # UTM coordinates: the file holds the doubles themselves
    assert vertices.dtype == np.float64 and vertices.shape == (100, 3)
    assert triangles.dtype == np.int32 and triangles.shape[1] == 3
    assert report["evaluated"] and report["rms_cloud_to_mesh"] > 0.0


def bun0():
    """share/bun0.pcd (ASCII, float32 fields) as the tools read it: float32 values widened to double."""
    with open(shipped("share/bun0.pcd"), encoding="ascii") as f:
        lines = f.read().splitlines()
    start = lines.index("DATA ascii") + 1
    return np.array([[np.float32(w) for w in line.split()[:3]] for line in lines[start:]], dtype=np.float64)


def test_float32_mesh_equals_the_tool_bit_for_bit(tmp_path):
    options = {"vertices": 60, "iterations": 50000, "seed": 3, "plane": "lsq", "domain": "hull"}
    _, _, report = assert_same_as_tool(bun0(), shipped("share/bun0.pcd"), tmp_path, options)
    assert not report["float64"]


def test_hierarchy_equals_the_tool_and_returns_every_level(tmp_path):
    options = {"levels": [30, 60], "iterations": 50000, "seed": 2}
    vertices, _, report = assert_same_as_tool(samp54(), shipped("share/samp54.txt"), tmp_path, options)
    levels = report["level_meshes"]
    assert [len(v) for v, _ in levels] == [30, 60]
    assert levels[1][0].tobytes() == vertices.tobytes()
    assert len(vertices) == 60


def test_the_module_names_its_version():
    assert olsa.__version__.count(".") == 2


def test_two_calls_give_the_same_mesh_and_report():
    points = samp54()
    first, second = olsa.reconstruct(points, **FAST), olsa.reconstruct(points, **FAST)
    assert first[0].tobytes() == second[0].tobytes()
    assert np.array_equal(first[1], second[1])
    assert without_times(first[2]) == without_times(second[2])


def test_a_time_budget_is_reproduced_by_its_reported_steps():
    points = samp54()
    vertices, triangles, report = olsa.reconstruct(points, vertices=100, seconds=0.5)
    assert report["seconds_budget"] == 0.5 and report["optimizing_seconds"] <= 1.1 * 0.5
    again = olsa.reconstruct(points, vertices=100, iterations=report["iterations"],
                             steps_per_temperature=report["steps_per_level"])
    assert again[0].tobytes() == vertices.tobytes() and np.array_equal(again[1], triangles)
    assert olsa.reconstruct(points, vertices=100, quality="fast", iterations=1000)[2]["quality"] == "fast"


def test_any_array_layout_gives_the_same_mesh():
    points = samp54()
    strided = np.asfortranarray(points)
    assert not strided.flags.c_contiguous
    assert olsa.reconstruct(strided, **FAST)[0].tobytes() == olsa.reconstruct(points, **FAST)[0].tobytes()
    assert olsa.reconstruct(points.tolist(), **FAST)[0].tobytes() == olsa.reconstruct(points, **FAST)[0].tobytes()


def test_the_gil_is_released_while_it_runs():
    points, done, ticks = samp54(), threading.Event(), [0]

    def count():
        while not done.is_set():
            ticks[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = ticks[0]
        olsa.reconstruct(points, vertices=100, iterations=400000, seed=1, no_evaluate=True)
        during = ticks[0] - before
    finally:
        done.set()
        counter.join()
    # Holding the GIL, the counter would get at most a few switch intervals' worth of ticks.
    assert during > 100000


def test_non_finite_rows_are_skipped_and_counted():
    points = samp54()
    with_nan = np.insert(points, [5, 100], [[np.nan, 0.0, 0.0], [1.0, np.inf, 2.0]], axis=0)
    clean, dirty = olsa.reconstruct(points, **FAST), olsa.reconstruct(with_nan, **FAST)
    assert clean[0].tobytes() == dirty[0].tobytes()
    assert dirty[2]["skipped_points"] == 2 and dirty[2]["input_points"] == len(points) + 2


def tool_error(tmp_path, points, options):
    """olsa_reconstruct's message for `points` written as a .xyz file."""
    cloud = tmp_path / "cloud.xyz"
    np.savetxt(cloud, points, fmt="%.17g")
    done = subprocess.run([RECONSTRUCT, str(cloud), str(tmp_path / "out.ply"), *tool_args(options), "-quiet"],
                          capture_output=True, text=True, check=False)
    assert done.returncode != 0
    assert not os.path.exists(tmp_path / "out.ply")
    return done.stderr


@pytest.mark.parametrize("points, options", [
    (np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), {}),                       # too few points
    (np.array([[i, 2.0 * i, 3.0 * i] for i in range(10)], float), {}),     # a line, no surface
    (samp54()[:50], {"vertices": 400}),                                     # budget larger than the cloud
    (samp54()[:50], {"vertices": 2}),                                       # out of range
    (samp54()[:50], {"cooling": 1.5}),
    (samp54()[:50], {"init": "best"}),
    (samp54()[:50], {"levels": [60, 30]}),
    (samp54()[:50], {"plane": (0, 0, 0, 1)}),
    (samp54()[:50], {"max_error": 0.5, "vertices": 10}),
    (samp54()[:50], {"seconds": 0}),
    (samp54()[:50], {"seconds": float("nan")}),
    (samp54()[:50], {"quality": "superb"}),
    (samp54()[:50], {"seconds": 1, "levels": [10, 20]}),
])
def test_bad_input_raises_the_tools_message(tmp_path, points, options):
    with pytest.raises(ValueError) as error:
        olsa.reconstruct(points, **options)
    message = str(error.value)
    assert message and message in tool_error(tmp_path, points, options)


def test_all_non_finite_raises_the_loaders_message():
    with pytest.raises(ValueError, match=r"no finite point \(2 NaN/Inf points\)"):
        olsa.reconstruct(np.full((2, 3), np.nan))


@pytest.mark.parametrize("points", [np.zeros((10, 2)), np.zeros(9), np.zeros((2, 3, 3))])
def test_wrong_shape_raises(points):
    with pytest.raises(ValueError, match=r"points must be an \(N, 3\) array, got shape"):
        olsa.reconstruct(points)


def test_unknown_or_file_keywords_raise_type_error():
    with pytest.raises(TypeError, match="unexpected keyword argument 'report'"):
        olsa.reconstruct(samp54(), report="r.json")
    with pytest.raises(TypeError, match="unexpected keyword argument 'vertex'"):
        olsa.reconstruct(samp54(), vertex=10)
    with pytest.raises(TypeError, match="force takes True or False"):
        olsa.reconstruct(samp54(), force=1)
