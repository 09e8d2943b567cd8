#!/usr/bin/env python3
"""Self-test of mesh_checker.py: pins every definition with unit cells and small meshes written
as real .vtu files through VTK, so the reader path is exercised too.

    python3 mesh_checker_selftest.py      (exit 0 on success)
"""

import io
import math
import os
import subprocess
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout

import numpy as np
import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_checker as mc  # noqa: E402

HEX, WED, PYR, TET = mc.HEXAHEDRON, mc.WEDGE, mc.PYRAMID, mc.TETRA
S3 = math.sqrt(3.0)
CUBE = np.array([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
                 (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)], float)
# Right unit wedge: equilateral base, unit edges; (0,1,2) clockwise seen from the top (VTK).
WEDGE_EQ = np.array([(0, 0, 0), (0.5, S3 / 2, 0), (1, 0, 0),
                     (0, 0, 1), (0.5, S3 / 2, 1), (1, 0, 1)])
WEDGE_HALF = np.array([(0, 0, 0), (0, 1, 0), (1, 0, 0), (0, 0, 1), (0, 1, 1), (1, 0, 1)], float)
H = 1 / math.sqrt(2.0)  # height of the square pyramid with all edges 1
PYR_EQ = np.array([(-.5, -.5, 0), (.5, -.5, 0), (.5, .5, 0), (-.5, .5, 0), (0, 0, H)])
TET_REG = np.array([(0, 0, 0), (1, 0, 0), (0.5, S3 / 2, 0), (0.5, S3 / 6, math.sqrt(2 / 3.0))])


def write_vtu(path, points, cells, cell_data=None):
    """cells: list of (vtk type, node ids). Double precision points so values are exact."""
    g = vtk.vtkUnstructuredGrid()
    p = vtk.vtkPoints()
    p.SetDataTypeToDouble()
    for x in np.asarray(points, float):
        p.InsertNextPoint(*x)
    g.SetPoints(p)
    for t, ids in cells:
        il = vtk.vtkIdList()
        for i in ids:
            il.InsertNextId(int(i))
        g.InsertNextCell(t, il)
    for name, vals in (cell_data or {}).items():
        a = vtk.vtkIntArray()
        a.SetName(name)
        for v in vals:
            a.InsertNextValue(int(v))
        g.GetCellData().AddArray(a)
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(g)
    assert w.Write() == 1
    return path


def sj(points, ctype):
    return mc.corner_scaled_jacobians(np.asarray(points, float)[None], ctype)[0]


def vol(points, ctype):
    return mc.cell_volumes(np.asarray(points, float)[None], ctype)[0]


def trilinear_volume(X):
    """Independent reference: 2x2x2 Gauss of det J of the trilinear hex map on [0,1]^3."""
    ref = CUBE
    g = [0.5 - 0.5 / S3, 0.5 + 0.5 / S3]
    v = 0.0
    for xi in g:
        for eta in g:
            for zeta in g:
                q = np.array([xi, eta, zeta])
                # d N_i / d q_j for N_i = prod_j (ref_ij q_j + (1 - ref_ij)(1 - q_j))
                f = ref * q + (1 - ref) * (1 - q)
                dN = np.empty((8, 3))
                for j in range(3):
                    others = np.prod(np.delete(f, j, axis=1), axis=1)
                    dN[:, j] = (2 * ref[:, j] - 1) * others
                v += np.linalg.det(X.T @ dN) / 8.0
    return v


class Cells(unittest.TestCase):
    """Unit cells pin the corner tables, the scaling and the face orientations."""

    def test_hex(self):
        np.testing.assert_allclose(sj(CUBE, HEX), np.ones(8), atol=1e-15)
        self.assertAlmostEqual(vol(CUBE, HEX), 1.0, places=14)
        # Rigid motion + uniform scaling leave SJ alone.
        th = 0.7
        R = np.array([[math.cos(th), -math.sin(th), 0], [math.sin(th), math.cos(th), 0],
                      [0, 0, 1]]) @ np.array([[1, 0, 0], [0, math.cos(1.1), -math.sin(1.1)],
                                              [0, math.sin(1.1), math.cos(1.1)]])
        X = 3.0 * CUBE @ R.T + (4e5, 6e6, -3e3)
        np.testing.assert_allclose(sj(X, HEX), np.ones(8), atol=1e-9)
        self.assertAlmostEqual(vol(X, HEX), 27.0, places=6)
        inv = CUBE[[4, 5, 6, 7, 0, 1, 2, 3]]
        np.testing.assert_allclose(sj(inv, HEX), -np.ones(8), atol=1e-15)
        self.assertAlmostEqual(vol(inv, HEX), -1.0, places=14)

    def test_wedge(self):
        np.testing.assert_allclose(sj(WEDGE_EQ, WED), np.ones(6), atol=1e-14)
        self.assertAlmostEqual(vol(WEDGE_EQ, WED), S3 / 4, places=14)
        # Half cube: the right-angle corners score 2/sqrt(3), the 45-degree ones sqrt(2/3).
        a, b = 2 / S3, math.sqrt(2 / 3.0)
        np.testing.assert_allclose(sj(WEDGE_HALF, WED), [a, b, b, a, b, b], atol=1e-14)
        self.assertAlmostEqual(vol(WEDGE_HALF, WED), 0.5, places=14)
        for inv in (WEDGE_EQ[[3, 4, 5, 0, 1, 2]], WEDGE_EQ[[0, 2, 1, 3, 5, 4]]):
            self.assertTrue((sj(inv, WED) < 0).all())
            self.assertLess(vol(inv, WED), 0)

    def test_pyramid(self):
        np.testing.assert_allclose(sj(PYR_EQ, PYR), np.ones(8), atol=1e-14)
        self.assertAlmostEqual(vol(PYR_EQ, PYR), H / 3, places=14)
        below = PYR_EQ.copy()
        below[4, 2] = -H
        self.assertTrue((sj(below, PYR) < 0).all())
        self.assertLess(vol(below, PYR), 0)
        flipped = PYR_EQ[[0, 3, 2, 1, 4]]
        self.assertTrue((sj(flipped, PYR) < 0).all())
        # Apex tet i is the corner tet of base node i, so its sign always agrees: the apex
        # entries add the apex angle to the quality, not a different validity verdict.
        rng = np.random.default_rng(5)
        P = PYR_EQ + rng.normal(scale=0.4, size=(2000, 5, 3))
        s = mc.corner_scaled_jacobians(P, PYR)
        np.testing.assert_array_equal(np.sign(s[:, :4]), np.sign(s[:, 4:]))
        # An oblique pyramid with its apex above the base plane is valid, just poor.
        lean = PYR_EQ.copy()
        lean[4] = (2.0, 0.0, 0.3)
        self.assertTrue(0 < sj(lean, PYR).min() < 0.5)

    def test_tet(self):
        np.testing.assert_allclose(sj(TET_REG, TET), np.ones(4), atol=1e-14)
        self.assertAlmostEqual(vol(TET_REG, TET), 1 / (6 * math.sqrt(2)), places=14)
        inv = TET_REG[[0, 2, 1, 3]]
        self.assertTrue((sj(inv, TET) < 0).all())
        self.assertLess(vol(inv, TET), 0)

    def test_tet_matches_verdict(self):
        """VTK's vtkMeshQuality is Verdict: for tets the definitions coincide exactly."""
        rng = np.random.default_rng(3)
        for _ in range(20):
            X = rng.normal(size=(4, 3))
            if vol(X, TET) < 0:
                X = X[[0, 2, 1, 3]]
            g = vtk.vtkUnstructuredGrid()
            p = vtk.vtkPoints()
            p.SetDataTypeToDouble()
            for x in X:
                p.InsertNextPoint(*x)
            g.SetPoints(p)
            il = vtk.vtkIdList()
            for i in range(4):
                il.InsertNextId(i)
            g.InsertNextCell(TET, il)
            q = vtk.vtkMeshQuality()
            q.SetInputData(g)
            q.SetTetQualityMeasureToScaledJacobian()
            q.Update()
            ref = q.GetOutput().GetCellData().GetArray("Quality").GetValue(0)
            self.assertAlmostEqual(sj(X, TET).min(), ref, places=12)

    def test_sheared_hex_volume_is_trilinear(self):
        rng = np.random.default_rng(7)
        X = CUBE + rng.uniform(-0.2, 0.2, size=(8, 3))  # warped faces, still valid
        X = X * (2.0, 0.5, 3.0) + (5e5, 7e6, -2e3)
        self.assertGreater(sj(X, HEX).min(), 0)
        ref = trilinear_volume(X)
        self.assertAlmostEqual(vol(X, HEX), ref, delta=1e-9 * ref)
        # The faces really are warped, so a flat-face (tet split) volume would not pass.
        warp = np.linalg.det(X[[1, 2, 3]] - X[0])
        self.assertGreater(abs(warp), 1e-3)


class Meshes(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def run_check(self, name, points, cells, cell_data=None, **kw):
        return mc.check(write_vtu(self.path(name), points, cells, cell_data), **kw)

    def cli(self, *args):
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            rc = mc.main(list(args))
        return rc, out.getvalue(), err.getvalue()

    def test_unit_cube(self):
        r = self.run_check("cube.vtu", CUBE, [(HEX, range(8))])
        self.assertTrue(r["ok"], r["violations"])
        self.assertEqual(r["statistics"]["scaled_jacobian"]["hexahedron"]["min"], 1.0)
        self.assertAlmostEqual(r["volume"]["total"], 1.0, places=14)
        self.assertEqual(r["conformity"]["boundary_faces"], {"tri": 0, "quad": 6})
        self.assertTrue(r["conformity"]["boundary_closed"])
        self.assertEqual(r["statistics"]["hex_fraction_by_count"], 1.0)

    def block(self, n=2):
        """n^3 unit hexes; returns points, cells."""
        idx = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i  # noqa: E731
        pts = [(i, j, k) for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)]
        cells = []
        for k in range(n):
            for j in range(n):
                for i in range(n):
                    b = [idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k)]
                    cells.append((HEX, b + [x + (n + 1) ** 2 for x in b]))
        return np.array(pts, float), cells

    def test_block_of_eight(self):
        pts, cells = self.block(2)
        layer = [0, 0, 0, 0, 1, 1, 1, 1]
        r = self.run_check("block.vtu", pts, cells, {"layer": layer, "block": [7] * 8})
        self.assertTrue(r["ok"], r["violations"])
        self.assertAlmostEqual(r["volume"]["total"], 8.0, places=13)
        c = r["conformity"]
        self.assertTrue(c["boundary_closed"])
        self.assertEqual(c["faces"], 36)
        self.assertEqual(c["boundary_faces"]["quad"], 24)
        self.assertEqual(r["statistics"]["cell_data_counts"],
                         {"layer": {"0": 4, "1": 4}, "block": {"7": 8}})
        rc, out, err = self.cli(self.path("block.vtu"), "--json", self.path("b.json"),
                                "--expect-volume", "8", "--volume-rtol", "1e-12")
        self.assertEqual((rc, err), (0, ""))
        self.assertTrue(os.path.getsize(self.path("b.json")) > 0)
        rc, _, err = self.cli(self.path("block.vtu"), "--expect-volume", "8.1")
        self.assertEqual(rc, 1)
        self.assertIn("VIOLATED volume", err)

    def test_inverted_hex(self):
        r = self.run_check("inv.vtu", CUBE, [(HEX, [4, 5, 6, 7, 0, 1, 2, 3])])
        v = r["validity"]
        self.assertFalse(v["valid"])
        self.assertEqual(v["nonpositive_corner"]["count"], 1)
        self.assertEqual(v["nonpositive_volume"]["count"], 1)
        self.assertEqual(v["nonpositive_corner"]["examples"][0]["cell"], 0)
        rc, _, err = self.cli(self.path("inv.vtu"))
        self.assertEqual(rc, 1)
        self.assertIn("VIOLATED validity", err)

    def test_unit_cells_through_files(self):
        for name, X, t, v in (("wedge", WEDGE_EQ, WED, S3 / 4), ("pyramid", PYR_EQ, PYR, H / 3),
                              ("tetra", TET_REG, TET, 1 / (6 * math.sqrt(2)))):
            r = self.run_check(name + ".vtu", X, [(t, range(len(X)))])
            self.assertTrue(r["ok"], (name, r["violations"]))
            self.assertAlmostEqual(r["statistics"]["scaled_jacobian"][name]["min"], 1.0, 13)
            self.assertAlmostEqual(r["volume"]["total"], v, places=14)

    def test_touching_hexes_with_offset_nodes(self):
        # Second hex shifted by half a cell in y: no shared ids, each hex closed on its own.
        pts = np.concatenate([CUBE, CUBE + (1, 0.5, 0)])
        r = self.run_check("offset.vtu", pts, [(HEX, range(8)), (HEX, range(8, 16))])
        c = r["conformity"]
        self.assertFalse(c["conforming"])
        self.assertGreater(c["boundary_contacts"]["count"], 0)
        self.assertEqual(c["duplicate_points"]["count"], 0)
        touched = {e["touched_cell"] for e in c["boundary_contacts"]["examples"]}
        self.assertEqual(touched, {0, 1})
        # Same, sharing the edge x=1,y=0 by id: the boundary is then open (edge used 4 times).
        pts2 = np.concatenate([CUBE, [(2, 0, 0), (2, 1.5, 0), (1, 1.5, 0),
                                      (2, 0, 1), (2, 1.5, 1), (1, 1.5, 1)]])
        r = self.run_check("offset2.vtu", pts2,
                           [(HEX, range(8)), (HEX, [1, 8, 9, 10, 5, 11, 12, 13])])
        c = r["conformity"]
        self.assertFalse(c["conforming"])
        self.assertFalse(c["boundary_closed"])
        self.assertGreater(c["open_boundary_edges"]["count"], 0)

    def test_quad_meets_two_triangles(self):
        apex = len(CUBE)
        pts = np.concatenate([CUBE, [(1.5, 0.5, 0.5)]])
        # Face x=1 of the hex (1,2,6,5) covered by triangles (1,2,6) and (1,6,5).
        cells = [(HEX, range(8)), (TET, [1, 2, 6, apex]), (TET, [1, 6, 5, apex])]
        r = self.run_check("q2t.vtu", pts, cells)
        self.assertTrue(r["validity"]["valid"], r["validity"])
        q = r["conformity"]["quad_meets_two_triangles"]
        self.assertEqual(q["count"], 1)
        self.assertEqual(q["examples"][0]["quad_cell"], 0)
        self.assertEqual(sorted(q["examples"][0]["triangle_cells"]), [1, 2])
        self.assertFalse(r["conformity"]["conforming"])
        rc, _, err = self.cli(self.path("q2t.vtu"))
        self.assertEqual(rc, 1)
        self.assertIn("quads meeting two triangles", err)

    def test_folded_and_overused_faces(self):
        # B reuses A's top face as its own top but lies inside A: both valid, they overlap.
        pts = np.concatenate([CUBE, CUBE[:4] + (0, 0, 0.5), CUBE[4:] + (0, 0, 1)])
        A, B, C = range(8), [8, 9, 10, 11, 4, 5, 6, 7], [4, 5, 6, 7, 12, 13, 14, 15]
        r = self.run_check("fold.vtu", pts, [(HEX, A), (HEX, B)])
        self.assertTrue(r["validity"]["valid"])
        same = r["conformity"]["interior_faces_with_both_cells_on_one_side"]
        self.assertEqual((same["count"], same["examples"][0]["cells"]), (1, [0, 1]))
        self.assertFalse(r["conformity"]["conforming"])
        r = self.run_check("three.vtu", pts, [(HEX, A), (HEX, B), (HEX, C)])
        over = r["conformity"]["faces_shared_by_more_than_two_cells"]
        self.assertEqual((over["count"], over["examples"][0]["cells"]), (1, [0, 1, 2]))

    def test_hex_pyramid_tets_transition(self):
        # Cube [1,2]x[0,1]^2 next to the unit hex: a pyramid on the shared quad, apex at its
        # centre, and two tets per remaining face.
        far = CUBE + (1, 0, 0)
        pts = np.concatenate([CUBE, far[[1, 2, 5, 6]], [(1.5, 0.5, 0.5)]])
        # local ids of `far` -> global: its x=1 nodes 0,3,4,7 are the hex's 1,2,5,6
        g = {0: 1, 3: 2, 4: 5, 7: 6, 1: 8, 2: 9, 5: 10, 6: 11}
        c = 12
        cells = [(HEX, range(8)), (PYR, [1, 2, 6, 5, c])]  # base ccw seen from the apex
        for face in mc.QUAD_FACES[HEX]:
            if set(face) == {0, 3, 4, 7}:
                continue
            a, b, cc, d = (g[i] for i in face)  # outward; tets (a,c,b,centre) are positive
            cells += [(TET, [a, cc, b, c]), (TET, [a, d, cc, c])]
        r = self.run_check("transition.vtu", pts, cells)
        self.assertTrue(r["ok"], r["violations"])
        self.assertAlmostEqual(r["volume"]["total"], 2.0, places=14)
        self.assertTrue(r["conformity"]["boundary_closed"])
        self.assertEqual(r["statistics"]["cells_by_type"],
                         {"tetra": 10, "hexahedron": 1, "pyramid": 1})
        self.assertAlmostEqual(r["statistics"]["hex_fraction_by_volume"], 0.5, places=14)

    def test_sheared_hex_file(self):
        rng = np.random.default_rng(11)
        X = CUBE + rng.uniform(-0.2, 0.2, size=(8, 3))
        r = self.run_check("sheared.vtu", X, [(HEX, range(8))])
        self.assertTrue(r["ok"], r["violations"])
        self.assertAlmostEqual(r["volume"]["total"], trilinear_volume(X), places=14)

    def test_duplicate_points(self):
        # Two hexes whose common face is duplicated: topologically two closed boxes.
        pts = np.concatenate([CUBE, CUBE + (1, 0, 0)])
        r = self.run_check("dup.vtu", pts, [(HEX, range(8)), (HEX, range(8, 16))])
        c = r["conformity"]
        self.assertTrue(c["boundary_closed"])  # why duplicates must be looked for
        self.assertEqual(c["duplicate_points"]["count"], 4)
        self.assertEqual(sorted(tuple(e["points"]) for e in c["duplicate_points"]["examples"]),
                         [(1, 8), (2, 11), (5, 12), (6, 15)])
        self.assertFalse(c["conforming"])
        # Near duplicates inside the tolerance count, points beyond it do not.
        pts[8] += (1e-11, 0, 0)
        r = self.run_check("dup2.vtu", pts, [(HEX, range(8)), (HEX, range(8, 16))])
        self.assertEqual(r["conformity"]["duplicate_points"]["count"], 4)
        r = self.run_check("dup3.vtu", pts, [(HEX, range(8)), (HEX, range(8, 16))],
                           dup_rtol=1e-13)
        self.assertEqual(r["conformity"]["duplicate_points"]["count"], 3)

    def test_unsupported_and_unreadable(self):
        r = self.run_check("voxel.vtu", CUBE[[0, 1, 3, 2, 4, 5, 7, 6]], [(11, range(8))])
        self.assertFalse(r["ok"])
        self.assertEqual(r["cell_types"]["unsupported"]["types"], {"11": 1})
        r = self.run_check("mixed.vtu", np.concatenate([CUBE, CUBE + (5, 0, 0)]),
                           [(11, range(8)), (HEX, range(8, 16))])
        self.assertEqual([v["property"] for v in r["violations"]], ["cell_types"])
        self.assertAlmostEqual(r["volume"]["total"], 1.0, places=14)
        r = self.run_check("empty.vtu", CUBE, [])
        self.assertEqual([v["property"] for v in r["violations"]], ["cell_types"])
        bad = self.path("garbage.vtu")
        with open(bad, "w") as f:
            f.write("<VTKFile type='UnstructuredGrid'> not really")
        for p in (bad, self.path("missing.vtu")):
            rc, _, err = self.cli(p)
            self.assertEqual(rc, 2)
            self.assertIn("cannot read", err)

    def test_command_line(self):
        p = write_vtu(self.path("cli.vtu"), CUBE, [(HEX, range(8))])
        here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mesh_checker.py")
        out = subprocess.run([sys.executable, here, p, "--expect-volume", "1"],
                             capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("hexahedron", out.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
