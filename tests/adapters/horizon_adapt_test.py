"""adapters.horizon on the Reek top horizon (an RMS IRAP binary grid of 20 m cells): fewer triangles than the
grid taken every second node, and a smaller vertical error at the grid's nodes, the coarse grid's error
computed here with numpy from its structure; skipped without the public models beside the checkout."""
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


def every_second_node(points):
    """The grid's nodes (origin, 20 m, 140 degrees, as its header says) every second node in i and j, each coarse
    cell cut along the diagonal the reader uses: its triangle count and its vertical error at every fine node."""
    x0, y0, angle = 468895.125, 5932889.5, np.radians(140.000015)
    u = (points[:, 0] - x0) * np.cos(angle) + (points[:, 1] - y0) * np.sin(angle)
    v = -(points[:, 0] - x0) * np.sin(angle) + (points[:, 1] - y0) * np.cos(angle)
    i, j = np.rint(u / 20).astype(int), np.rint(v / 20).astype(int)
    nx, ny = i.max() + 1, j.max() + 1
    z = np.full((nx + 2, ny + 2), np.nan)
    z[i, j] = points[:, 2]
    k = 2
    ci, cj = (i // k) * k, (j // k) * k
    fi, fj = (i - ci) / k, (j - cj) / k
    a, b, c, d = z[ci, cj], z[ci + k, cj], z[ci + k, cj + k], z[ci, cj + k]
    coarse = np.where(fi >= fj, a + fi * (b - a) + fj * (c - b), a + fj * (d - a) + fi * (c - d))
    error = np.abs(coarse - points[:, 2])[~np.isnan(coarse)]
    corners = z[0:nx:k, 0:ny:k]
    full = np.isfinite(corners[:-1, :-1] + corners[1:, :-1] + corners[1:, 1:] + corners[:-1, 1:])
    return 2 * int(full.sum()), float(error.max())


@unittest.skipUnless(GRID.exists(), f"the Reek models are not in {SHARED}")
class HorizonAdapt(TempDirTestCase):
    tmp_prefix = "horizon-adapt"

    def test_fewer_triangles_and_a_smaller_error_than_a_coarser_grid(self):
        wf = self.tmp / "adapt.yaml"
        wf.write_text(
            "basinmesh: 1\nname: reek-adapt\nstages:\n"
            f"  grid:  {{ type: readers.irap_binary, params: {{ path: '{GRID}' }} }}\n"
            "  adapt: { type: adapters.horizon, in: { model: grid.model }, params: { error: 1.0, h_min: 5, h_max: 500 } }\n"
            "  fine:  { type: writers.vtp, in: { model: grid.model }, params: { path: \"${cwd}/grid.vtp\" } }\n"
            "  write: { type: writers.vtp, in: { model: adapt.model }, params: { path: \"${cwd}/adapted.vtp\" } }\n")
        r = subprocess.run([BIN, "run", str(wf)], cwd=self.tmp, capture_output=True, text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        said = re.search(r"(\d+) triangles -> (\d+) \((\d+) points\); largest vertical distance to its former nodes "
                         r"([0-9.e+-]+)", r.stderr)
        self.assertIsNotNone(said, r.stderr)
        fine, adapted_triangles = read_vtp_triangles(self.tmp / "grid.vtp"), read_vtp_triangles(self.tmp / "adapted.vtp")[1]
        self.assertEqual(int(said.group(1)), len(fine[1]))
        self.assertEqual(int(said.group(2)), len(adapted_triangles))
        coarse_triangles, coarse_error = every_second_node(fine[0])
        print(f"adapted {len(adapted_triangles)} triangles, {said.group(4)} m; every second node {coarse_triangles} "
              f"triangles, {coarse_error:.3f} m", file=sys.stderr)
        self.assertLess(len(adapted_triangles), coarse_triangles)
        self.assertLess(float(said.group(4)), coarse_error / 3)


if __name__ == "__main__":
    unittest.main()
