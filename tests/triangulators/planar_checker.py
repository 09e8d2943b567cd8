#!/usr/bin/env python3
"""Independent checker for basinmesh planar triangle meshes (VTK XML unstructured grids of triangles at z = 0).

Written apart from the triangulator on purpose: the file is read with VTK's own reader (and meshio's,
which must agree), and every number is recomputed here from the raw arrays.

    python3 planar_checker.py MESH.vtu [--min-angle DEGREES] [--area A]
    exit 0: valid; 1: a property violated (each named on stderr); 2: the file could not be read

Checked: every cell a VTK triangle (type 5) with a positive area (counter-clockwise seen from +z); every z
exactly 0; no point unused; no two points equal; every edge used by one triangle (the border) or by two
triangles in opposite directions (conforming, no fold); the border edges form closed loops; with
--min-angle, the smallest angle; with --area, the total area (relative 1e-9). The report (JSON on stdout)
also gives the Delaunay violations of the interior edges in floating point (an in-circle determinant
above 1e-9 of its magnitude), which a constrained triangulation may have only across its segments.
"""
import argparse
import json
import math
import sys
from collections import defaultdict

import numpy as np


def read(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfPoints() == 0:
        raise ValueError(f"{path}: no points")
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    types = vtk_to_numpy(grid.GetCellTypesArray())
    cells = grid.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    arrays = {grid.GetPointData().GetArrayName(i): vtk_to_numpy(grid.GetPointData().GetArray(i))
              for i in range(grid.GetPointData().GetNumberOfArrays())}
    return points, types, offsets, connectivity, arrays


def is_planar(path):
    """True when every cell of the file is a triangle: a mesh for this checker, not a volume mesh."""
    types = read(path)[1]
    return len(types) > 0 and bool(np.all(types == 5))


def check(path, min_angle=None, area=None):
    points, types, offsets, connectivity, arrays = read(path)
    violations = []
    if not np.all(types == 5):
        violations.append(f"{int(np.sum(types != 5))} cells are not triangles")
    if not np.all(np.diff(offsets) == 3):
        violations.append("a cell without 3 nodes")
        return {"ok": False, "violations": violations}
    tri = connectivity.reshape(-1, 3)
    import meshio

    other = meshio.read(path)
    blocks = [b for b in other.cells if b.type == "triangle"]
    if len(other.points) != len(points) or sum(len(b.data) for b in blocks) != len(tri):
        violations.append("meshio reads other counts than VTK")
    if np.any(points[:, 2] != 0):
        violations.append("a point off z = 0")
    used = np.zeros(len(points), bool)
    used[tri.ravel()] = True
    if not used.all():
        violations.append(f"{int((~used).sum())} points are unused")
    if len({(x, y) for x, y in points[:, :2].tolist()}) != len(points):
        violations.append("two points are equal")
    a, b, c = points[tri[:, 0], :2], points[tri[:, 1], :2], points[tri[:, 2], :2]
    twice = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    if np.any(twice <= 0):
        violations.append(f"{int(np.sum(twice <= 0))} triangles are not counter-clockwise")
    edges = defaultdict(list)  # (from, to) -> opposite vertex
    for t in tri.tolist():
        for i in range(3):
            edges[(t[i], t[(i + 1) % 3])].append(t[(i + 2) % 3])
    if any(len(v) > 1 for v in edges.values()):
        violations.append("an edge is used twice in one direction (a fold or an overlap)")
    border = [e for e in edges if (e[1], e[0]) not in edges]
    out_degree = defaultdict(int)
    in_degree = defaultdict(int)
    for s, e in border:
        out_degree[s] += 1
        in_degree[e] += 1
    if any(out_degree[v] != in_degree[v] for v in set(out_degree) | set(in_degree)):
        violations.append("the border edges do not close into loops")
    not_delaunay = 0
    for (s, e), opposite in edges.items():
        twin = edges.get((e, s))
        if twin is None or s > e:
            continue
        p = [points[i, :2] - points[twin[0], :2] for i in (s, e, opposite[0])]
        m = np.array([[q[0], q[1], q[0] ** 2 + q[1] ** 2] for q in p])
        scale = np.prod(np.abs(m).max(axis=0)) + 1e-300
        not_delaunay += np.linalg.det(m) > 1e-9 * scale
    angles = []
    for p, q, r in ((a, b, c), (b, c, a), (c, a, b)):
        u, v = q - p, r - p
        angles.append(np.degrees(np.arctan2(np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]), (u * v).sum(axis=1))))
    smallest = float(np.min(angles)) if len(tri) else 0.0
    if min_angle is not None and smallest < min_angle:
        violations.append(f"smallest angle {smallest:.3f} degrees below {min_angle}")
    total = float(twice.sum() / 2)
    if area is not None and not math.isclose(total, area, rel_tol=1e-9):
        violations.append(f"area {total!r}, expected {area!r}")
    return {"ok": not violations, "violations": violations, "points": len(points), "cells": len(tri),
            "border_edges": len(border), "min_angle": smallest, "area": total, "not_delaunay": int(not_delaunay),
            "point_arrays": sorted(arrays)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh")
    parser.add_argument("--min-angle", type=float)
    parser.add_argument("--area", type=float)
    args = parser.parse_args()
    try:
        report = check(args.mesh, args.min_angle, args.area)
    except (OSError, ValueError) as e:
        print(e, file=sys.stderr)
        return 2
    print(json.dumps(report))
    for v in report["violations"]:
        print(v, file=sys.stderr)
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
