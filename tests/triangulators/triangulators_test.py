"""triangulators.delaunay and triangulators.from_boundary through the command line, on Triangle files, each
mesh checked by planar_checker.py (VTK's and meshio's readers, every number recomputed)."""
import os
import random
import subprocess
import sys
import unittest
from pathlib import Path

SOURCE = Path(os.environ["BASINMESH_SOURCE_DIR"])
BIN = os.environ["BASINMESH_BIN"]
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(SOURCE / "tests" / "support"))
import planar_checker  # noqa: E402
from testing import TempDirTestCase  # noqa: E402


def write_poly(path, points, segments, holes=()):
    lines = [f"{len(points)} 2 0 0"] + [f"{i} {x!r} {y!r}" for i, (x, y) in enumerate(points)]
    lines += [f"{len(segments)} 1"] + [f"{i} {a} {b} {label}" for i, (a, b, label) in enumerate(segments)]
    lines += [str(len(holes))] + [f"{i} {x!r} {y!r}" for i, (x, y) in enumerate(holes)]
    path.write_text("\n".join(lines) + "\n")


def loop(points, segments, corners, per_side, label):
    first = len(points)
    for (ax, ay), (bx, by) in zip(corners, corners[1:] + corners[:1]):
        for k in range(per_side):
            t = k / per_side
            points.append((ax + t * (bx - ax), ay + t * (by - ay)))
    count = len(points) - first
    segments += [(first + k, first + (k + 1) % count, label) for k in range(count)]


class Triangulators(TempDirTestCase):
    tmp_prefix = "triangulators"

    def run_workflow(self, text, *options):
        wf = self.tmp / "wf.yaml"
        wf.write_text(text)
        return subprocess.run([BIN, "run", str(wf), "-q", *options], cwd=self.tmp, capture_output=True, text=True,
                              timeout=300)

    def test_the_shipped_square_meets_the_angle_target_with_its_sides_kept(self):
        for ratio, least, most in (("1.4142135623730951", 13000, 17000), ("1", 26000, 34000)):
            with self.subTest(split_ratio=ratio):
                r = subprocess.run([BIN, "run", str(SOURCE / "workflows" / "square-from-boundary.yaml"), "-q",
                                    "--set", f"mesh.split_ratio={ratio}"], cwd=self.tmp,
                                   capture_output=True, text=True, timeout=300)
                self.assertEqual(r.returncode, 0, r.stderr)
                mesh = self.tmp / "square-from-boundary" / "mesh.vtu"
                report = planar_checker.check(str(mesh), min_angle=20, area=1.0)
                self.assertTrue(report["ok"], report["violations"])
                self.assertEqual(report["border_edges"], 400)
                self.assertEqual(report["not_delaunay"], 0)
                self.assertEqual(report["point_arrays"], ["h"])
                self.assertGreater(report["points"], least)
                self.assertLess(report["points"], most)
                # Triangle's files keep the side labels on the 400 boundary segments.
                poly = (self.tmp / "square-from-boundary" / "mesh.poly").read_text().split("\n")
                header = next(line for line in poly if line.strip() and not line.startswith("#"))
                self.assertEqual(header.split()[0], "0")  # the points are in mesh.node
                segment_header = poly.index("400 1")
                labels = [int(line.split()[3]) for line in poly[segment_header + 1:segment_header + 401]]
                self.assertEqual(sorted(set(labels)), [1, 2, 3, 4])

    def test_random_points_in_a_square_with_a_hole_give_an_empty_circle_everywhere(self):
        points, segments = [], []
        loop(points, segments, [(0, 0), (1, 0), (1, 1), (0, 1)], 20, 1)
        loop(points, segments, [(0.4, 0.4), (0.6, 0.4), (0.6, 0.6), (0.4, 0.6)], 5, 2)
        rng = random.Random(3)
        points += [(rng.random(), rng.random()) for _ in range(3000)]
        write_poly(self.tmp / "cloud.poly", points, segments)
        r = self.run_workflow(
            "basinmesh: 1\nname: cloud\nstages:\n"
            "  read: { type: readers.poly, params: { path: cloud.poly } }\n"
            "  tri:  { type: triangulators.delaunay, in: { graph: read.graph }, params: { region: parity } }\n"
            "  vtu:  { type: writers.vtu_2d, in: { mesh: tri.mesh }, params: { path: \"${cwd}/cloud.vtu\" } }\n")
        self.assertEqual(r.returncode, 0, r.stderr)
        inside = sum(1 for x, y in points[100:] if not (0.4 < x < 0.6 and 0.4 < y < 0.6))
        report = planar_checker.check(str(self.tmp / "cloud.vtu"), area=1 - 0.04)
        self.assertTrue(report["ok"], report["violations"])
        self.assertEqual(report["points"], 100 + inside)
        self.assertEqual(report["border_edges"], 100)
        self.assertEqual(report["not_delaunay"], 0)

    def test_crossing_segments_are_refused_and_nothing_is_written(self):
        write_poly(self.tmp / "cross.poly", [(0, 0), (2, 0), (2, 2), (0, 2)], [(0, 2, 1), (1, 3, 1)])
        r = self.run_workflow(
            "basinmesh: 1\nname: cross\nstages:\n"
            "  read: { type: readers.poly, params: { path: cross.poly } }\n"
            "  tri:  { type: triangulators.delaunay, in: { graph: read.graph } }\n"
            "  vtu:  { type: writers.vtu_2d, in: { mesh: tri.mesh }, params: { path: \"${cwd}/cross.vtu\" } }\n")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("segment 1 (2 0 to 0 2) crosses segment 0 at its edge (2 2 to 0 0): segments may meet only at "
                      "their end points; insert the crossing point into both", r.stderr)
        self.assertFalse((self.tmp / "cross.vtu").exists())


if __name__ == "__main__":
    unittest.main()
