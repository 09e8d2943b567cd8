#!/usr/bin/env python3
"""Independent checker for basinmesh volume meshes (VTK XML unstructured grids, .vtu).

It is written apart from the mesher on purpose: no basinmesh code, the file is read with VTK's
own reader and every number is recomputed here from the raw point and connectivity arrays, so a
bug in the mesher's own bookkeeping cannot vouch for itself.

    python3 mesh_checker.py MESH.vtu [--json OUT.json] [--expect-volume V --volume-rtol R]
    exit 0: valid and conforming (and volume within tolerance when asked)
    exit 1: some property violated (each one named on stderr)
    exit 2: the input could not be read

Definitions (pinned with unit cells by mesh_checker_selftest.py)
------------------------------------------------------------------
Cell types: VTK_TETRA 10, VTK_HEXAHEDRON 12, VTK_WEDGE 13, VTK_PYRAMID 14, VTK node order.

Scaled Jacobian (Verdict style). At a corner k with edges e1 = p_a - p_k, e2 = p_b - p_k,
e3 = p_c - p_k, listed in ``CORNERS`` as (k, a, b, c) so that the triple is right-handed for a
positively oriented cell:     sj = s * det(e1, e2, e3) / (|e1| |e2| |e3|)
(a zero-length edge gives 0). The cell value is the minimum over its corners; a cell with any
value <= 0 is invalid. The factor s makes the ideal cell of each type score exactly 1, as in
Verdict: hex 1 (unit cube), tet sqrt(2) (regular tet), wedge 2/sqrt(3) (right prism on an
equilateral triangle, "right unit wedge"), pyramid sqrt(2) (square pyramid with all edges equal).
Unlike Verdict nothing is clamped or folded, so the sign always tells validity; a wedge corner
with a right angle in its triangle scores 2/sqrt(3) > 1 (the cell minimum of a wedge cannot).
The pyramid apex has four edges; it is scored as the apex corner of the four tets
(b[i-1], b[i], b[i+1], apex), i.e. apex plus two consecutive base edges, using the apex's three
real edges to b[i-1], b[i+1], b[i] (Verdict instead uses tets through the base centre).

Volume: divergence theorem per cell, V = 1/3 sum_faces int x.n dA over outward faces, with
coordinates taken relative to the cell's first node (large UTM offsets would otherwise cancel).
Triangles are flat (exact); a quad is the bilinear patch x(u,v) and int x.(x_u x x_v) du dv is
evaluated with 2x2 Gauss points, exact since the integrand has degree <= 2 in u and in v. This is
exactly the volume of the trilinear (hex) / VTK-linear (wedge, pyramid) map, i.e. int det J.

Conformity: faces keyed by their sorted node ids; each is used by 1 (boundary) or 2 cells. Also
reported: boundary quads exactly covered by two boundary triangles; boundary edges not used by
exactly two boundary faces (open / non-manifold boundary); interior faces whose two cells lie on
the same side (same orientation in both: cells overlap or fold); duplicate points; and
"boundary contacts": a boundary node or boundary-face centroid lying on another boundary face
that does not contain it. The last one is geometric and catches what topology cannot see: two
blocks touching with non-matching or duplicated nodes each have a perfectly closed boundary.
Limitation: a hanging node on a strongly warped quad may sit farther than the tolerance from
both triangulations of the quad and then escapes the contact test.
"""

import argparse
import itertools
import json
import math
import os
import sys

import numpy as np

TETRA, HEXAHEDRON, WEDGE, PYRAMID = 10, 12, 13, 14
NAMES = {TETRA: "tetra", HEXAHEDRON: "hexahedron", WEDGE: "wedge", PYRAMID: "pyramid"}
NNODES = {TETRA: 4, HEXAHEDRON: 8, WEDGE: 6, PYRAMID: 5}

# (corner, a, b, c): det(p_a - p_k, p_b - p_k, p_c - p_k) > 0 for a positively oriented cell.
CORNERS = {
    # Verdict's hex triples: bottom 0-3 counter-clockwise seen from the top 4-7.
    HEXAHEDRON: [(0, 1, 3, 4), (1, 2, 0, 5), (2, 3, 1, 6), (3, 0, 2, 7),
                 (4, 7, 5, 0), (5, 4, 6, 1), (6, 5, 7, 2), (7, 6, 4, 3)],
    # VTK wedge: (0,1,2)'s right-hand normal points away from (3,4,5), hence (prev, next, up)
    # at the bottom and (next, prev, down) at the top.
    WEDGE: [(0, 2, 1, 3), (1, 0, 2, 4), (2, 1, 0, 5),
            (3, 4, 5, 0), (4, 5, 3, 1), (5, 3, 4, 2)],
    # Base 0-3 counter-clockwise seen from apex 4: base corners (next, prev, apex); the apex as
    # corner of the tets (b[i-1], b[i], b[i+1], apex).
    PYRAMID: [(0, 1, 3, 4), (1, 2, 0, 4), (2, 3, 1, 4), (3, 0, 2, 4),
              (4, 3, 1, 0), (4, 0, 2, 1), (4, 1, 3, 2), (4, 2, 0, 3)],
    # VTK tet: positive when (p1-p0) x (p2-p0) . (p3-p0) > 0.
    TETRA: [(0, 1, 2, 3), (1, 2, 0, 3), (2, 0, 1, 3), (3, 0, 2, 1)],
}
SJ_SCALE = {HEXAHEDRON: 1.0, WEDGE: 2.0 / math.sqrt(3.0), PYRAMID: math.sqrt(2.0),
            TETRA: math.sqrt(2.0)}

# Faces with outward right-hand normals (the volume integral needs the orientation, the
# same-side test relies on it too).
TRI_FACES = {
    TETRA: [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)],
    HEXAHEDRON: [],
    WEDGE: [(0, 1, 2), (3, 5, 4)],
    PYRAMID: [(0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
}
QUAD_FACES = {
    TETRA: [],
    HEXAHEDRON: [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6),
                 (3, 0, 4, 7)],
    WEDGE: [(0, 3, 4, 1), (1, 4, 5, 2), (2, 5, 3, 0)],
    PYRAMID: [(0, 3, 2, 1)],
}

MAX_EXAMPLES = 20
CHUNK = 1 << 17  # cells per vectorised batch: bounds the (n, corners, 3) temporaries
STAT_ARRAYS = ("layer", "k", "block", "cell_type")
_G = 0.5 / math.sqrt(3.0)
GAUSS_2X2 = [(0.5 + su * _G, 0.5 + sv * _G) for su in (-1, 1) for sv in (-1, 1)]  # weight 1/4


class MeshReadError(Exception):
    pass


class Mesh:
    """Raw arrays of an unstructured grid: the checker works on these only."""

    def __init__(self, points, types, offsets, connectivity, cell_data=None):
        self.points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        self.types = np.asarray(types, dtype=np.int64)
        self.offsets = np.asarray(offsets, dtype=np.int64)
        self.connectivity = np.asarray(connectivity, dtype=np.int64)
        self.cell_data = cell_data or {}


def read_vtu(path):
    """Read with VTK's own XML reader; any reader error or missing structure -> MeshReadError."""
    from vtkmodules.vtkCommonCore import (vtkLogger, vtkObject, vtkOutputWindow,
                                          vtkStringOutputWindow)
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy

    if not os.path.isfile(path):
        raise MeshReadError("no such file: %s" % path)
    reader = vtkXMLUnstructuredGridReader()
    if not reader.CanReadFile(path):
        raise MeshReadError("not a VTK XML unstructured grid: %s" % path)
    # VTK only raises ErrorEvent while warnings are displayed: force that on, but send the text
    # to a string window so a broken file yields a message instead of terminal noise.
    display = vtkObject.GetGlobalWarningDisplay()
    previous = vtkOutputWindow.GetInstance()
    verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    vtkObject.GlobalWarningDisplayOn()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    errors = []
    try:
        reader.AddObserver("ErrorEvent", lambda *_: errors.append(1))
        reader.SetFileName(path)
        reader.Update()
    finally:
        vtkOutputWindow.SetInstance(previous)
        vtkObject.SetGlobalWarningDisplay(display)
        vtkLogger.SetStderrVerbosity(verbosity)
    grid = reader.GetOutput()
    if errors or reader.GetErrorCode() or grid is None:
        text = " ".join(window.GetOutput().split())[:300]
        raise MeshReadError("VTK reader failed on %s: %s" % (path, text))
    n_cells = grid.GetNumberOfCells()
    pts = grid.GetPoints()
    points = vtk_to_numpy(pts.GetData()) if pts is not None else np.zeros((0, 3))
    if n_cells:
        cells = grid.GetCells()
        offsets = vtk_to_numpy(cells.GetOffsetsArray())
        conn = vtk_to_numpy(cells.GetConnectivityArray())
        types = vtk_to_numpy(grid.GetCellTypesArray())
    else:
        offsets, conn, types = np.zeros(1), np.zeros(0), np.zeros(0)
    cell_data = {}
    cd = grid.GetCellData()
    for name in STAT_ARRAYS:
        arr = cd.GetArray(name)
        if arr is not None and arr.GetNumberOfTuples() == n_cells:
            cell_data[name] = vtk_to_numpy(arr).copy()
    return Mesh(points, types, offsets, conn, cell_data)


# ---------------------------------------------------------------- per-cell geometry

def corner_scaled_jacobians(P, ctype):
    """P: (n, k, 3) node coordinates of n cells of one type -> (n, len(CORNERS[ctype]))."""
    k, a, b, c = np.array(CORNERS[ctype]).T
    e1, e2, e3 = P[:, a] - P[:, k], P[:, b] - P[:, k], P[:, c] - P[:, k]
    det = np.einsum("nij,nij->ni", np.cross(e1, e2), e3)
    lengths = (np.linalg.norm(e1, axis=2) * np.linalg.norm(e2, axis=2)
               * np.linalg.norm(e3, axis=2))
    sj = np.divide(det, lengths, out=np.zeros_like(det), where=lengths > 0)
    return sj * SJ_SCALE[ctype]


def cell_volumes(P, ctype):
    """Exact volume of each cell's (tri)linear map via the divergence theorem, see module doc."""
    P = P - P[:, :1]  # shift per cell: the surface integral is origin-free, rounding is not
    vol = np.zeros(len(P))
    for a, b, c in TRI_FACES[ctype]:
        vol += np.einsum("ni,ni->n", P[:, a], np.cross(P[:, b], P[:, c])) / 6.0
    for a, b, c, d in QUAD_FACES[ctype]:
        A, B, C, D = P[:, a], P[:, b], P[:, c], P[:, d]
        for u, v in GAUSS_2X2:
            x = (1 - u) * (1 - v) * A + u * (1 - v) * B + u * v * C + (1 - u) * v * D
            xu = (1 - v) * (B - A) + v * (C - D)
            xv = (1 - u) * (D - A) + u * (C - B)
            vol += np.einsum("ni,ni->n", x, np.cross(xu, xv)) * (0.25 / 3.0)
    return vol


def two_point_flux_errors(mesh):
    """Per interior face (faces matched by their sorted nodes): the two-point flux error of a linear
    pressure field at its worst over the field's directions, |T d - A n| / A, with node-mean centres,
    Newell normals, half transmissibilities A n.(c_f - x) / |c_f - x|^2 and T their harmonic sum
    (0 when one is not positive). The independent reading of analyzers.quality's tpfa_flux_error."""
    pts, types, off, con = mesh.points, mesh.types, mesh.offsets, mesh.connectivity
    centre = np.zeros((len(types), 3))
    rows, cells = [], []
    for t in np.unique(types):
        t = int(t)
        ids = np.flatnonzero(types == t)
        k = int(off[ids[0] + 1] - off[ids[0]])
        nodes = con[off[ids][:, None] + np.arange(k)]
        centre[ids] = pts[nodes].mean(axis=1)
        for face in TRI_FACES[t] + QUAD_FACES[t]:
            f = nodes[:, list(face)]
            if f.shape[1] == 3:
                f = np.concatenate([f, np.full((len(f), 1), -1)], axis=1)
            rows.append(f)
            cells.append(ids)
    rows, cells = np.concatenate(rows), np.concatenate(cells)
    key = np.sort(rows, axis=1)
    _, count, order, starts = _group_rows(key)
    pair = starts[count == 2]
    a, b = order[pair], order[pair + 1]  # the two sides of each interior face
    poly = rows[a]
    quad = poly[:, 3] >= 0
    corners = pts[np.where(poly < 0, poly[:, :1], poly)]  # a triangle's missing corner repeats its first
    nxt = np.roll(corners, -1, axis=1)
    normal = 0.5 * np.cross(corners, nxt).sum(axis=1)  # the area vector, outward from cell a
    mid = np.where(quad[:, None], corners.mean(axis=1), corners[:, :3].mean(axis=1))
    area = np.linalg.norm(normal, axis=1)
    unit = normal / area[:, None]
    xa, xb = centre[cells[a]], centre[cells[b]]
    ha, hb = mid - xa, mid - xb
    ta = area * np.einsum("ij,ij->i", unit, ha) / np.einsum("ij,ij->i", ha, ha)
    tb = -area * np.einsum("ij,ij->i", unit, hb) / np.einsum("ij,ij->i", hb, hb)
    t = np.where((ta > 0) & (tb > 0), 1.0 / (1.0 / np.where(ta > 0, ta, 1) + 1.0 / np.where(tb > 0, tb, 1)), 0.0)
    return np.linalg.norm(t[:, None] * (xb - xa) - area[:, None] * unit, axis=1) / area


# ---------------------------------------------------------------- helpers

def _group_rows(rows):
    """Group identical rows. Returns (group id per row, count per group, order, group starts in
    order). The sort is stable, so inside a group rows keep their original (id) order."""
    n = len(rows)
    if n == 0:
        z = np.zeros(0, np.int64)
        return z, z, z, z
    order = np.lexsort(rows.T[::-1])
    s = rows[order]
    new = np.ones(n, bool)
    new[1:] = (s[1:] != s[:-1]).any(axis=1)
    starts = np.flatnonzero(new)
    inv = np.empty(n, np.int64)
    inv[order] = np.cumsum(new) - 1
    return inv, np.diff(np.append(starts, n)), order, starts


def _problem(count, examples):
    return {"count": int(count), "examples": examples[:MAX_EXAMPLES]}


def _coords(pts, ids):
    return [[float(x) for x in pts[i]] for i in ids]


def _jsonable(obj):
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


# ---------------------------------------------------------------- conformity pieces

def _orientation_sign(rows):
    """+1/-1 for the cyclic direction of each face row, independent of its starting node."""
    k = rows.shape[1]
    i = np.arange(len(rows))
    m = np.argmin(rows, axis=1)
    return np.where(rows[i, (m + 1) % k] < rows[i, (m - 1) % k], 1, -1)


def _analyse_faces(rows, owners, pts, kind):
    """Shared-face bookkeeping for one face kind (tri or quad). Returns boundary mask + problems."""
    inv, counts, order, starts = _group_rows(np.sort(rows, axis=1))
    boundary = counts[inv] == 1
    over = np.flatnonzero(counts > 2)
    over_ex = []
    for g in over[:MAX_EXAMPLES]:
        members = order[starts[g]:starts[g] + counts[g]]
        over_ex.append({"face": kind, "nodes": rows[members[0]].tolist(),
                        "cells": sorted(owners[members].tolist()),
                        "coords": _coords(pts, rows[members[0]])})
    # Two cells on the same side of their common face traverse it in the same direction.
    pair = starts[counts == 2]
    f1, f2 = order[pair], order[pair + 1]
    sign = _orientation_sign(rows)
    same = np.flatnonzero(sign[f1] == sign[f2])
    same_ex = [{"face": kind, "nodes": rows[f1[j]].tolist(),
                "cells": [int(owners[f1[j]]), int(owners[f2[j]])],
                "coords": _coords(pts, rows[f1[j]])} for j in same[:MAX_EXAMPLES]]
    return boundary, len(counts), (len(over), over_ex), (len(same), same_ex)


def _quads_on_two_triangles(bquad, bquad_cell, btri, btri_cell, pts):
    """Boundary quads whose 4 nodes are exactly two boundary triangles sharing a diagonal."""
    if len(bquad) == 0 or len(btri) == 0:
        return 0, []
    a, b, c, d = bquad.T
    splits = [np.stack(t, 1) for t in ((a, b, c), (a, c, d), (a, b, d), (b, c, d))]
    allrows = np.sort(np.concatenate([btri] + splits), axis=1)
    inv, counts, order, starts = _group_rows(allrows)
    n_t, n_q = len(btri), len(bquad)
    tri_of_group = np.full(len(counts), -1)
    tri_of_group[inv[:n_t]] = np.arange(n_t)
    hit = [tri_of_group[inv[n_t + s * n_q:n_t + (s + 1) * n_q]] for s in range(4)]
    split1 = (hit[0] >= 0) & (hit[1] >= 0)
    split2 = (hit[2] >= 0) & (hit[3] >= 0)
    bad = np.flatnonzero(split1 | split2)
    ex = []
    for q in bad[:MAX_EXAMPLES]:
        t1, t2 = (hit[0][q], hit[1][q]) if split1[q] else (hit[2][q], hit[3][q])
        ex.append({"quad_cell": int(bquad_cell[q]), "quad_nodes": bquad[q].tolist(),
                   "triangle_cells": [int(btri_cell[t1]), int(btri_cell[t2])],
                   "coords": _coords(pts, bquad[q])})
    return len(bad), ex


def _open_boundary_edges(bfaces, bcells, pts):
    """Edges of the boundary faces not used by exactly two boundary faces."""
    edges, owner = [], []
    for rows, cells in zip(bfaces, bcells):
        k = rows.shape[1]
        for i in range(k):
            edges.append(np.sort(rows[:, [i, (i + 1) % k]], axis=1))
            owner.append(cells)
    edges = np.concatenate(edges)
    if len(edges) == 0:
        return 0, []
    owner = np.concatenate(owner)
    key = edges[:, 0].astype(np.int64) * (int(edges.max()) + 1) + edges[:, 1]
    _, first, counts = np.unique(key, return_index=True, return_counts=True)
    bad = np.flatnonzero(counts != 2)
    ex = [{"nodes": edges[first[j]].tolist(), "boundary_faces_using_it": int(counts[j]),
           "a_cell": int(owner[first[j]]), "coords": _coords(pts, edges[first[j]])}
          for j in bad[:MAX_EXAMPLES]]
    return len(bad), ex


def _duplicate_points(pts, ids, tol):
    """Pairs of distinct points in one cell of any of 8 grids of cell size 2*tol shifted by 0 or
    tol per axis: every pair closer than tol per coordinate shares a cell of at least one of
    them, and no reported pair is 2*tol or more apart per coordinate."""
    if len(ids) < 2:
        return 0, 0, []
    p = pts[ids]
    shifts = [(0.0, 0.0, 0.0)] if tol <= 0 else itertools.product((0.0, tol), repeat=3)
    base = p.min(axis=0)
    found = []
    for shift in shifts:
        key = p if tol <= 0 else np.floor((p - base + shift) / (2 * tol)).astype(np.int64)
        inv, counts, order, starts = _group_rows(key)
        rep = order[starts][inv]  # the lowest index of each group (stable sort)
        m = np.flatnonzero(rep != np.arange(len(p)))
        found.append(np.stack([rep[m], m], 1))
    pairs = np.unique(np.concatenate(found), axis=0)
    pairs = ids[pairs]
    ex = [{"points": pr.tolist(), "distance": float(np.linalg.norm(pts[pr[0]] - pts[pr[1]])),
           "coords": _coords(pts, pr)} for pr in pairs[:MAX_EXAMPLES]]
    return len(pairs), len(np.unique(pairs)), ex


def _boundary_contacts(pts, btri, bquad, btri_cell, bquad_cell, tol):
    """Boundary nodes / face centroids lying (within tol) on a boundary face not containing them.
    Candidate pairs come from a uniform bin grid, so the cost stays near linear."""
    n_t, n_q = len(btri), len(bquad)
    n_f = n_t + n_q
    if n_f == 0 or tol <= 0:
        return 0, []
    face_nodes = np.concatenate([np.pad(btri, ((0, 0), (0, 1)), constant_values=-1), bquad])
    face_cell = np.concatenate([btri_cell, bquad_cell])
    # Quads are tested as both of their triangulations so a point on either diagonal half is seen.
    tris = np.concatenate([btri] + [bquad[:, s] for s in ((0, 1, 2), (0, 2, 3), (0, 1, 3),
                                                          (1, 2, 3))])
    tri_face = np.concatenate([np.arange(n_t)] + [n_t + np.arange(n_q)] * 4)
    A, B, C = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]
    lo = np.minimum(np.minimum(A, B), C) - tol
    hi = np.maximum(np.maximum(A, B), C) + tol

    bnodes = np.unique(face_nodes[face_nodes >= 0])
    centroids = np.concatenate([pts[btri].mean(axis=1), pts[bquad].mean(axis=1)])
    Q = np.concatenate([pts[bnodes], centroids])
    q_node = np.concatenate([bnodes, np.full(n_f, -2)])
    q_face = np.concatenate([np.full(len(bnodes), -2), np.arange(n_f)])

    origin = lo.min(axis=0)
    h = max(float(np.median((hi - lo).max(axis=1))), tol)
    while True:  # grow the bins until large faces no longer explode the entry count
        i0 = np.floor((lo - origin) / h).astype(np.int64)
        i1 = np.floor((hi - origin) / h).astype(np.int64)
        span = i1 - i0 + 1
        nbins = span.prod(axis=1)
        dims = i1.max(axis=0) + 1
        if nbins.sum() <= 8 * len(tris) + (1 << 20) and float(np.prod(dims.astype(float))) < 2**62:
            break
        h *= 2.0

    def lin(ix):
        return (ix[:, 0] * dims[1] + ix[:, 1]) * dims[2] + ix[:, 2]

    ent_tri = np.repeat(np.arange(len(tris)), nbins)
    local = np.arange(len(ent_tri)) - np.repeat(np.cumsum(nbins) - nbins, nbins)
    sp = span[ent_tri]
    loc3 = np.stack([local // (sp[:, 1] * sp[:, 2]), (local // sp[:, 2]) % sp[:, 1],
                     local % sp[:, 2]], axis=1)
    ent_key = lin(i0[ent_tri] + loc3)
    o = np.argsort(ent_key, kind="stable")
    ent_key, ent_tri = ent_key[o], ent_tri[o]
    qbin = np.clip(np.floor((Q - origin) / h).astype(np.int64), 0, dims - 1)
    qkey = lin(qbin)
    left = np.searchsorted(ent_key, qkey, "left")
    cnt = np.searchsorted(ent_key, qkey, "right") - left

    hits = []
    for s in range(0, len(Q), 1 << 15):
        qi = np.arange(s, min(s + (1 << 15), len(Q)))
        c = cnt[qi]
        pq = np.repeat(qi, c)
        pe = np.repeat(left[qi], c) + np.arange(len(pq)) - np.repeat(np.cumsum(c) - c, c)
        pt = ent_tri[pe]
        f = tri_face[pt]
        own = (face_nodes[f] == q_node[pq][:, None]).any(axis=1) | (f == q_face[pq])
        pq, pt, f = pq[~own], pt[~own], f[~own]
        a = A[pt]
        v0, v1, v2 = B[pt] - a, C[pt] - a, Q[pq] - a
        n = np.cross(v0, v1)
        nn = np.linalg.norm(n, axis=1)
        ok = nn > 0
        dist = np.abs(np.einsum("ij,ij->i", v2, n)) / np.where(ok, nn, 1.0)
        d00, d01, d11 = (v0 * v0).sum(1), (v0 * v1).sum(1), (v1 * v1).sum(1)
        d20, d21 = (v2 * v0).sum(1), (v2 * v1).sum(1)
        den = np.where(ok, nn * nn, 1.0)
        bv = (d11 * d20 - d01 * d21) / den
        bw = (d00 * d21 - d01 * d20) / den
        bu = 1.0 - bv - bw
        # tol in barycentric units: tol divided by the triangle's smallest height
        emax = np.sqrt(np.maximum(np.maximum(d00, d11), ((C[pt] - B[pt]) ** 2).sum(1)))
        eps = tol * emax / np.where(ok, nn, 1.0)
        inside = np.minimum(np.minimum(bu, bv), bw) >= -eps
        m = ok & (dist <= tol) & inside
        hits.append(np.stack([pq[m], f[m]], 1))
    hits = np.unique(np.concatenate(hits), axis=0) if hits else np.zeros((0, 2), np.int64)
    ex = []
    for q, f in hits[:MAX_EXAMPLES]:
        e = {"kind": "node" if q_node[q] >= 0 else "face_centroid",
             "point": [float(x) for x in Q[q]],
             "touched_cell": int(face_cell[f]),
             "touched_face_nodes": [int(x) for x in face_nodes[f] if x >= 0]}
        if q_node[q] >= 0:
            e["node"] = int(q_node[q])
        else:
            e["cell"] = int(face_cell[q_face[q]])
            e["face_nodes"] = [int(x) for x in face_nodes[q_face[q]] if x >= 0]
        ex.append(e)
    return len(np.unique(hits[:, 0])), ex


# ---------------------------------------------------------------- the check

def check_mesh(mesh, dup_rtol=1e-9, contact_rtol=1e-7, expect_volume=None, volume_rtol=1e-6):
    pts, types, offsets, conn = mesh.points, mesh.types, mesh.offsets, mesh.connectivity
    n_pts, n_cells = len(pts), len(types)
    sizes = np.diff(offsets) if n_cells else np.zeros(0, np.int64)
    violations = []

    # --- cell types and well-formed connectivity
    supported = np.isin(types, list(NAMES))
    expected_size = np.zeros(n_cells, np.int64)
    for t, k in NNODES.items():
        expected_size[types == t] = k
    bad_ids = np.zeros(n_cells, bool)
    if len(conn):
        out = (conn < 0) | (conn >= n_pts)
        if out.any():
            cell_of = np.repeat(np.arange(n_cells), sizes)
            bad_ids[cell_of[out]] = True
    unsupported = np.flatnonzero(~supported)
    malformed = np.flatnonzero(supported & ((sizes != expected_size) | bad_ids))
    ut, uc = np.unique(types[unsupported], return_counts=True)
    type_report = {
        "cells_by_type": {NAMES[t]: int((types == t).sum()) for t in NAMES},
        "unsupported": {"count": len(unsupported),
                        "types": {int(t): int(c) for t, c in zip(ut, uc)},
                        "example_cells": unsupported[:MAX_EXAMPLES].tolist()},
        "malformed": {"count": len(malformed),
                      "example_cells": malformed[:MAX_EXAMPLES].tolist()},
    }
    if n_cells == 0:
        violations.append(("cell_types", "the mesh has no cells"))
    if len(unsupported):
        violations.append(("cell_types", "%d cells of unsupported VTK types %s"
                           % (len(unsupported), sorted(type_report["unsupported"]["types"]))))
    if len(malformed):
        violations.append(("cell_types", "%d cells with a wrong node count or node ids out of "
                           "range" % len(malformed)))
    usable = supported & (sizes == expected_size) & ~bad_ids

    groups = {}  # type -> (cell ids, (n, k) connectivity)
    id_type = np.int32 if n_pts < 2**31 else np.int64  # halves the face tables of big meshes
    for t, k in NNODES.items():
        ids = np.flatnonzero(usable & (types == t))
        if len(ids):
            groups[t] = (ids, conn[offsets[ids][:, None] + np.arange(k)].astype(id_type))

    used = np.zeros(n_pts, bool)
    for _, c in groups.values():
        used[c.ravel()] = True
    bb = pts[used] if used.any() else pts
    diag = float(np.linalg.norm(bb.max(axis=0) - bb.min(axis=0))) if len(bb) else 0.0

    # --- validity and volume, per cell
    sj_cell = np.full(n_cells, np.nan)
    worst = np.full(n_cells, -1)
    vol_cell = np.full(n_cells, np.nan)
    for t, (ids, c) in groups.items():
        wk = np.array(CORNERS[t])[:, 0]
        for s in range(0, len(ids), CHUNK):
            P = pts[c[s:s + CHUNK]]
            sj = corner_scaled_jacobians(P, t)
            j = np.argmin(sj, axis=1)
            sj_cell[ids[s:s + CHUNK]] = sj[np.arange(len(sj)), j]
            worst[ids[s:s + CHUNK]] = c[s:s + CHUNK][np.arange(len(sj)), wk[j]]
            vol_cell[ids[s:s + CHUNK]] = cell_volumes(P, t)

    def cell_example(i, **extra):
        nodes = conn[offsets[i]:offsets[i + 1]]
        e = {"cell": int(i), "type": NAMES[int(types[i])], "min_scaled_jacobian": sj_cell[i],
             "worst_corner_node": int(worst[i]), "volume": vol_cell[i],
             "nodes": nodes.tolist(), "coords": _coords(pts, nodes)}
        e.update(extra)
        return e

    neg_sj = np.flatnonzero(sj_cell <= 0)
    neg_vol = np.flatnonzero(vol_cell <= 0)
    invalid = np.union1d(neg_sj, neg_vol)
    validity = {
        "valid": len(invalid) == 0,
        "invalid_cells": len(invalid),
        "nonpositive_corner": _problem(len(neg_sj), [cell_example(i) for i in
                                                     neg_sj[:MAX_EXAMPLES]]),
        "nonpositive_volume": _problem(len(neg_vol), [cell_example(i) for i in
                                                      neg_vol[:MAX_EXAMPLES]]),
    }
    if len(neg_sj):
        violations.append(("validity", "%d cells with a corner scaled Jacobian <= 0"
                           % len(neg_sj)))
    if len(neg_vol):
        violations.append(("validity", "%d cells with volume <= 0" % len(neg_vol)))

    # --- conformity
    def collect(table):
        rows, owners = [], []
        for t, (ids, c) in groups.items():
            for f in table[t]:
                rows.append(c[:, list(f)])
                owners.append(ids)
        k = 3 if table is TRI_FACES else 4
        if not rows:
            return np.zeros((0, k), id_type), np.zeros(0, np.int64)
        return np.concatenate(rows), np.concatenate(owners)

    tri, tri_cell = collect(TRI_FACES)
    quad, quad_cell = collect(QUAD_FACES)
    tb, n_tri_faces, tri_over, tri_same = _analyse_faces(tri, tri_cell, pts, "tri")
    qb, n_quad_faces, quad_over, quad_same = _analyse_faces(quad, quad_cell, pts, "quad")
    btri, btri_cell, bquad, bquad_cell = tri[tb], tri_cell[tb], quad[qb], quad_cell[qb]

    n_over = tri_over[0] + quad_over[0]
    n_same = tri_same[0] + quad_same[0]
    n_q2t, q2t_ex = _quads_on_two_triangles(bquad, bquad_cell, btri, btri_cell, pts)
    n_open, open_ex = _open_boundary_edges([btri, bquad], [btri_cell, bquad_cell], pts)
    n_dup, n_dup_pts, dup_ex = _duplicate_points(pts, np.flatnonzero(used), dup_rtol * diag)
    n_contact, contact_ex = _boundary_contacts(pts, btri, bquad, btri_cell, bquad_cell,
                                               contact_rtol * diag)
    conformity = {
        "faces": n_tri_faces + n_quad_faces,
        "boundary_faces": {"tri": len(btri), "quad": len(bquad)},
        "faces_shared_by_more_than_two_cells": _problem(n_over, tri_over[1] + quad_over[1]),
        "interior_faces_with_both_cells_on_one_side": _problem(n_same,
                                                               tri_same[1] + quad_same[1]),
        "quad_meets_two_triangles": _problem(n_q2t, q2t_ex),
        "open_boundary_edges": _problem(n_open, open_ex),
        "boundary_closed": n_open == 0,
        "duplicate_points": dict(_problem(n_dup, dup_ex), points_involved=n_dup_pts,
                                 tolerance=dup_rtol * diag),
        "boundary_contacts": dict(_problem(n_contact, contact_ex),
                                  tolerance=contact_rtol * diag),
        "unused_points": int(n_pts - used.sum()),
    }
    for n, what in ((n_over, "faces shared by more than two cells"),
                    (n_same, "interior faces with both cells on the same side (overlap/fold)"),
                    (n_q2t, "boundary quads meeting two triangles"),
                    (n_open, "boundary edges not used by exactly two boundary faces (open "
                             "boundary)"),
                    (n_dup, "pairs of duplicate points"),
                    (n_contact, "boundary points lying on a boundary face they are not part of "
                                "(non-matching contact / hanging nodes)")):
        if n:
            violations.append(("conformity", "%d %s" % (n, what)))
    conformity["conforming"] = not any(p == "conformity" for p, _ in violations)

    # --- volume
    total = float(np.nansum(vol_cell))
    volume = {"total": total,
              "min_cell": float(np.nanmin(vol_cell)) if groups else None,
              "max_cell": float(np.nanmax(vol_cell)) if groups else None}
    if expect_volume is not None:
        err = abs(total - expect_volume) / (abs(expect_volume) if expect_volume else 1.0)
        volume.update(expected=expect_volume, rtol=volume_rtol, relative_error=err,
                      ok=bool(err <= volume_rtol))
        if err > volume_rtol:
            violations.append(("volume", "total volume %.12g differs from expected %.12g "
                               "(relative error %.3g > %.3g)"
                               % (total, expect_volume, err, volume_rtol)))

    # --- statistics
    by_type = {NAMES[t]: len(ids) for t, (ids, _) in groups.items()}
    vol_by_type = {NAMES[t]: float(vol_cell[ids].sum()) for t, (ids, _) in groups.items()}
    n_ok = sum(by_type.values())
    stats = {
        "cells_by_type": by_type,
        "volume_by_type": vol_by_type,
        "hex_fraction_by_count": by_type.get("hexahedron", 0) / n_ok if n_ok else 0.0,
        "hex_fraction_by_volume": (vol_by_type.get("hexahedron", 0.0) / total
                                   if total else 0.0),
        "scaled_jacobian": {NAMES[t]: {"min": float(sj_cell[ids].min()),
                                       "mean": float(sj_cell[ids].mean())}
                            for t, (ids, _) in groups.items()},
        "total_volume": total,
        "cell_data_counts": {},
    }
    for name, arr in mesh.cell_data.items():
        if arr.ndim != 1 or len(arr) != n_cells:
            continue
        vals, counts = np.unique(arr, return_counts=True)
        stats["cell_data_counts"][name] = {
            (str(int(v)) if float(v).is_integer() else str(float(v))): int(c)
            for v, c in zip(vals[:1000], counts[:1000])}

    return _jsonable({
        "points": n_pts,
        "cells": n_cells,
        "bounding_box_diagonal": diag,
        "cell_types": type_report,
        "validity": validity,
        "conformity": conformity,
        "volume": volume,
        "statistics": stats,
        "violations": [{"property": p, "message": m} for p, m in violations],
        "ok": not violations,
    })


def check(path, **options):
    """Read PATH (VTK XML unstructured grid) and check it; raises MeshReadError if unreadable.
    options: dup_rtol, contact_rtol, expect_volume, volume_rtol (see check_mesh)."""
    result = check_mesh(read_vtu(path), **options)
    result["file"] = os.path.abspath(path)
    return result


def _summary(r):
    st = r["statistics"]
    lines = ["%s: %d points, %d cells (%s)" % (
        r.get("file", "mesh"), r["points"], r["cells"],
        ", ".join("%s %d" % kv for kv in st["cells_by_type"].items()) or "none")]
    lines.append("volume %.12g; hex fraction %.1f%% by count, %.1f%% by volume" % (
        st["total_volume"], 100 * st["hex_fraction_by_count"],
        100 * st["hex_fraction_by_volume"]))
    for name, s in st["scaled_jacobian"].items():
        lines.append("scaled Jacobian %-10s min %.4f mean %.4f" % (name, s["min"], s["mean"]))
    for name, counts in st["cell_data_counts"].items():
        lines.append("%s: %s" % (name, ", ".join("%s:%d" % kv for kv in counts.items())))
    c = r["conformity"]
    lines.append("validity %s; conformity %s (%d boundary faces, boundary %s)" % (
        "OK" if r["validity"]["valid"] else "FAILED",
        "OK" if c["conforming"] else "FAILED",
        c["boundary_faces"]["tri"] + c["boundary_faces"]["quad"],
        "closed" if c["boundary_closed"] else "OPEN"))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mesh", help="VTK XML unstructured grid (.vtu)")
    ap.add_argument("--json", help="write the full report here")
    ap.add_argument("--expect-volume", type=float, help="expected total volume")
    ap.add_argument("--volume-rtol", type=float, default=1e-6,
                    help="relative tolerance for --expect-volume (default 1e-6)")
    ap.add_argument("--dup-rtol", type=float, default=1e-9,
                    help="duplicate-point tolerance, relative to the bounding-box diagonal")
    ap.add_argument("--contact-rtol", type=float, default=1e-7,
                    help="boundary-contact tolerance, relative to the bounding-box diagonal")
    a = ap.parse_args(argv)
    try:
        r = check(a.mesh, dup_rtol=a.dup_rtol, contact_rtol=a.contact_rtol,
                  expect_volume=a.expect_volume, volume_rtol=a.volume_rtol)
    except MeshReadError as e:
        print("mesh_checker: cannot read input: %s" % e, file=sys.stderr)
        if a.json:
            with open(a.json, "w") as f:
                json.dump({"file": a.mesh, "error": str(e), "ok": False}, f, indent=1)
        return 2
    print(_summary(r))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(r, f, indent=1)
    for v in r["violations"]:
        print("VIOLATED %s: %s" % (v["property"], v["message"]), file=sys.stderr)
    return 0 if r["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
