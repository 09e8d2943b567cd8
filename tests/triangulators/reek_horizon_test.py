"""triangulators.horizon on the Reek top horizon (an RMS IRAP binary grid) with its seven fault polygons
(an RMS xyz polygon file), checked with VTK's reader and a point-in-polygon test written here; skipped
without the public models beside the checkout."""
import os
import re
import subprocess
import sys
import unittest
from pathlib import Path

import numpy as np

SOURCE = Path(os.environ["BASINMESH_SOURCE_DIR"])
SHARED = Path(os.environ.get("BASINMESH_SHARED_DIR", SOURCE.parent / "shared")) / "data" / "xtgeo"
BIN = os.environ["BASINMESH_BIN"]
sys.path.insert(0, str(SOURCE / "tests" / "support"))
from testing import TempDirTestCase, read_vtp_triangles  # noqa: E402

GRID = SHARED / "01_topreek_rota.gri"
POLYGONS = SHARED / "top_upper_reek_faultpoly.xyz"


def read_polygons(path):
    """RMS xyz polygons: x y z lines, each polygon ended by a 999 line."""
    polygons, current = [], []
    for line in path.read_text().split("\n"):
        fields = line.split()
        if len(fields) < 3:
            continue
        x, y = float(fields[0]), float(fields[1])
        if x == 999.0:
            polygons.append(np.array(current))
            current = []
        else:
            current.append((x, y))
    return polygons


def inside(polygon, points):
    """Even-odd rule, vectorised over the points."""
    result = np.zeros(len(points), bool)
    x, y = points[:, 0], points[:, 1]
    for (px, py), (qx, qy) in zip(polygon, np.roll(polygon, 1, axis=0)):
        if py == qy:
            continue
        crosses = ((py > y) != (qy > y)) & (x < (qx - px) * (y - py) / (qy - py) + px)
        result ^= crosses
    return result


@unittest.skipUnless(GRID.exists() and POLYGONS.exists(), f"the Reek models are not in {SHARED}")
class ReekHorizon(TempDirTestCase):
    tmp_prefix = "reek-horizon"

    def test_the_top_horizon_with_its_fault_polygons_as_holes(self):
        wf = self.tmp / "reek.yaml"
        wf.write_text(
            "basinmesh: 1\nname: reek-top\nstages:\n"
            f"  grid:   {{ type: readers.irap_binary, params: {{ path: '{GRID}' }} }}\n"
            f"  faults: {{ type: readers.polygons_xyz, params: {{ path: '{POLYGONS}' }} }}\n"
            "  tri:    { type: triangulators.horizon, in: { model: grid.model, polygons: faults.polylines } }\n"
            "  write:  { type: writers.vtp, in: { model: tri.model }, params: { path: \"${cwd}/top.vtp\" } }\n")
        r = subprocess.run([BIN, "run", str(wf)], cwd=self.tmp, capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        info = re.search(r"tri: horizon 01_topreek_rota: (\d+) vertices, (\d+) triangles, (\d+) polygons as holes",
                         r.stderr)
        self.assertIsNotNone(info, r.stderr)
        self.assertEqual(int(info.group(3)), 7)
        points, triangles = read_vtp_triangles(self.tmp / "top.vtp")
        self.assertEqual(len(points), int(info.group(1)))
        self.assertEqual(len(triangles), int(info.group(2)))
        # 178,851 grid nodes: fewer now (the holes', and those beside the polygons), plus the polygon points.
        self.assertGreater(len(points), 170000)
        self.assertLess(len(points), 178851)
        a, b, c = (points[triangles[:, k], :2] for k in range(3))
        twice = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        self.assertTrue(np.all(twice > 0), "a triangle is not counter-clockwise in plan")
        centroids = (a + b + c) / 3
        for k, polygon in enumerate(read_polygons(POLYGONS)):
            self.assertEqual(int(inside(polygon, centroids).sum()), 0, f"triangles inside polygon {k}")
        # The grid's heights are kept: z up, between Reek's top depths.
        self.assertTrue(np.all((points[:, 2] < -1500) & (points[:, 2] > -2000)))


if __name__ == "__main__":
    unittest.main()
