"""Helpers of the binding's tests: the shipped clouds, the built tools, a PLY mesh reader."""
import json
import os
import subprocess

import numpy as np

SOURCE_DIR = os.environ["OLSA_SOURCE_DIR"]
RECONSTRUCT = os.environ["OLSA_RECONSTRUCT"]
EVALUATE = os.environ["OLSA_EVALUATE"]

# Keys whose values are times: they differ between any two runs.
TIME_KEYS = {"seconds", "init_seconds", "anneal_seconds", "iterations_per_second", "evaluate_ms", "project_ms",
             "optimize_ms", "cutting_seconds", "optimizing_seconds", "stitching_seconds", "index_ms",
             "cloud_to_mesh_ms", "mesh_to_cloud_ms", "spacing_ms", "vertical_ms", "validity_ms"}


def shipped(relative):
    return os.path.join(SOURCE_DIR, relative)


def samp54():
    """The airborne tile share/samp54.txt (x y z class, UTM): its x, y, z as the tools read them."""
    return np.loadtxt(shipped("share/samp54.txt"), usecols=(0, 1, 2), dtype=np.float64)


def run_tool(tool, *args):
    done = subprocess.run([tool, *args], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    return done


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def without_times(report):
    return {k: v for k, v in report.items() if k not in TIME_KEYS}


_PLY_TYPES = {"float": "<f4", "float32": "<f4", "double": "<f8", "float64": "<f8", "uchar": "u1", "uint8": "u1",
              "int": "<i4", "int32": "<i4", "uint": "<u4", "uint32": "<u4"}


def read_binary_ply(path):
    """(vertices, triangles) of a binary little-endian PLY with x, y, z and a list of vertex indices;
    the vertices keep their stored type (float32 or float64)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    assert "format binary_little_endian 1.0" in header
    elements, current = [], None
    for line in header:
        words = line.split()
        if words[0] == "element":
            current = {"name": words[1], "count": int(words[2]), "props": []}
            elements.append(current)
        elif words[0] == "property":
            current["props"].append(words[1:])
    offset, vertices, triangles = end, None, None
    for element in elements:
        if element["name"] == "vertex":
            dtype = np.dtype([(p[-1], _PLY_TYPES[p[0]]) for p in element["props"]])
            table = np.frombuffer(data, dtype=dtype, count=element["count"], offset=offset)
            offset += dtype.itemsize * element["count"]
            vertices = np.stack([table["x"], table["y"], table["z"]], axis=1)
        elif element["name"] == "face":
            (_, count_type, index_type, _), = element["props"]
            dtype = np.dtype([("n", _PLY_TYPES[count_type]), ("v", _PLY_TYPES[index_type], (3,))])
            table = np.frombuffer(data, dtype=dtype, count=element["count"], offset=offset)
            assert np.all(table["n"] == 3)
            offset += dtype.itemsize * element["count"]
            triangles = table["v"].astype(np.int32)
    return vertices, triangles
