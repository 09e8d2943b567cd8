"""workflows/adapt-analytic.yaml from a copy of the repository: the adapted mesh is a valid planar mesh (planar_checker.py),
its point array f is f at the vertices, and its L2 error, computed here with numpy as the issue defines it, beats
FreeFEM's adaptmesh (err = 0.01, 4 passes from a 5 x 5 square: 2,409 vertices, L2 error 0.0563)."""
import math
import os
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

import numpy as np

SOURCE = Path(os.environ["BASINMESH_SOURCE_DIR"])
BIN = os.environ["BASINMESH_BIN"]
sys.path.insert(0, str(SOURCE / "tests" / "triangulators"))
sys.path.insert(0, str(SOURCE / "tests" / "support"))
import planar_checker  # noqa: E402
from testing import TempDirTestCase  # noqa: E402


def f(x, y):
    return 10 * x**3 + y**3 + np.arctan2(0.01, np.sin(5 * y) - 2 * x)


def l2_error(points, triangles, values, cells=1000):
    """The P1 field minus f at the nodes of a cells x cells grid of [-1, 1]^2, integrated as a P1 field on the grid
    (each cell cut along its rising diagonal). Nodes are found triangle by triangle within its bounding box."""
    h = 2.0 / cells
    field = np.full((cells + 1, cells + 1), np.nan)
    for t in triangles:
        p = points[t, :2]
        lo = np.clip(np.floor((p.min(axis=0) + 1) / h).astype(int), 0, cells)
        hi = np.clip(np.ceil((p.max(axis=0) + 1) / h).astype(int), 0, cells)
        i, j = np.meshgrid(np.arange(lo[0], hi[0] + 1), np.arange(lo[1], hi[1] + 1), indexing="ij")
        x, y = -1 + i * h, -1 + j * h
        (ax, ay), (bx, by), (cx, cy) = p
        area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
        la = ((bx - x) * (cy - y) - (by - y) * (cx - x)) / area
        lb = ((cx - x) * (ay - y) - (cy - y) * (ax - x)) / area
        lc = 1 - la - lb
        inside = (la >= -1e-12) & (lb >= -1e-12) & (lc >= -1e-12)
        value = la * values[t[0]] + lb * values[t[1]] + lc * values[t[2]]
        field[i[inside], j[inside]] = value[inside]
    self_check = np.isnan(field).sum()
    i, j = np.meshgrid(np.arange(cells + 1), np.arange(cells + 1), indexing="ij")
    e = field - f(-1 + i * h, -1 + j * h)
    a, b, c, d = e[:-1, :-1], e[1:, :-1], e[1:, 1:], e[:-1, 1:]
    tri = lambda u, v, w: u * u + v * v + w * w + u * v + v * w + w * u  # noqa: E731
    return math.sqrt(float((tri(a, b, c) + tri(a, c, d)).sum()) * (h * h / 2) / 6), int(self_check)


class AdaptAnalytic(TempDirTestCase):
    tmp_prefix = "adapt-analytic"

    def test_the_adapted_mesh_beats_freefem(self):
        repo = self.tmp / "clone"
        for part in ("workflows", "share"):
            shutil.copytree(SOURCE / part, repo / part)
        r = subprocess.run([BIN, "run", str(repo / "workflows" / "adapt-analytic.yaml")], cwd=self.tmp,
                           capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        mesh = self.tmp / "adapt-analytic" / "mesh.vtu"
        report = planar_checker.check(str(mesh), area=4.0)
        self.assertTrue(report["ok"], report["violations"])
        self.assertEqual(report["point_arrays"], ["f"])
        points, _, _, connectivity, arrays = planar_checker.read(str(mesh))
        triangles = connectivity.reshape(-1, 3)
        np.testing.assert_allclose(arrays["f"], f(points[:, 0], points[:, 1]), rtol=0, atol=1e-12)
        error, missed = l2_error(points, triangles, arrays["f"])
        self.assertEqual(missed, 0, "grid nodes outside every triangle")
        self.assertLessEqual(len(points), 2409)
        self.assertLessEqual(error, 0.0563)
        # The stage's own measure says the same.
        said = float(r.stderr.split("f: L2 error ")[1].split()[0])
        self.assertAlmostEqual(said, error, delta=1e-6 * error + 1e-9)
        print(f"{len(points)} points, L2 error {error:.6f}", file=sys.stderr)


if __name__ == "__main__":
    unittest.main()
