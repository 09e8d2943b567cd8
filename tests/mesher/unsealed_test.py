"""Unsealed contacts: a basin whose horizon borders lie on the fault and box-side surfaces without sharing
their vertices (as Petrel and RMS export, and hand-built models look). sources.synthetic writes a sealed
basin as GOCAD TSurf; here every fault and side is triangulated again on its own, coarser grid over its
plane, and some horizon border vertices are pushed off their fault by a small gap. readers.gocad tags the
borders by distance and closes the gaps; the mesh must be valid and conforming with the exact volume.
A border edge that lies on no surface is refused when the model is read, naming the horizon and the place."""
import math
import os
import re
import subprocess
import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mesh_checker  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from testing import TempDirTestCase  # noqa: E402

BIN = os.environ["BASINMESH_BIN"]
THICKNESSES = (250, 300, 200, 350)


def basin_yaml(path, faults, fold):
    cols = list(zip(*faults)) if faults else [[], [], [], [], []]
    return (
        "basinmesh: 1\nname: unsealed\nstages:\n"
        f"  basin: {{ type: sources.synthetic, params: {{ thicknesses: {list(THICKNESSES)}, fold_amplitude: {fold}, "
        f"resolution: 200, fault_x: {list(cols[0])}, fault_y: {list(cols[1])}, fault_strike: {list(cols[2])}, "
        f"fault_dip: {list(cols[3])}, fault_throw: {list(cols[4])} }} }}\n"
        f"  write: {{ type: writers.tsurf, in: {{ model: basin.model }}, params: {{ path: {path} }} }}\n")


def mesh_yaml(model, out, cells=(50, 30)):
    return (
        "basinmesh: 1\nname: unsealed-mesh\nstages:\n"
        f"  read:     {{ type: readers.gocad,       params: {{ path: {model} }} }}\n"
        "  unfold:   { type: unfolders.harmonic,  in: { model: read.model } }\n"
        f"  grid:     {{ type: gridders.coons,      in: {{ model: unfold.model }}, params: {{ cells: [{cells[0]}, {cells[1]}] }} }}\n"
        "  match:    { type: matchers.nearest,    in: { grids: grid.grids } }\n"
        "  map:      { type: mappers.barycentric, in: { grids: match.grids } }\n"
        "  assemble: { type: assemblers.columns,  in: { grids: map.grids } }\n"
        "  fill:     { type: fillers.tetgen,      in: { mesh: assemble.mesh } }\n"
        f"  write:    {{ type: writers.vtu,         in: {{ mesh: fill.mesh }}, params: {{ path: {out} }} }}\n")


def volume(faults):
    """Box area x thickness, less each dipping north-south fault's heave strip."""
    area = 10000.0 * 6000.0
    for _, _, strike, dip, throw in faults:
        assert strike % 180 == 0
        area -= 6000.0 * throw / math.tan(math.radians(dip)) if dip < 90 else 0.0
    return area * sum(THICKNESSES)


class TSurf:
    """The objects of a .ts file as writers.tsurf writes them: the lines, the vertices (VRTX id = line
    order) and the triangles; a surface's TFACE parts are kept."""

    def __init__(self, text):
        self.objects = []
        for block in re.split(r"(?m)^(?=GOCAD TSurf 1$)", text):
            if not block.strip():
                continue
            lines = block.splitlines()
            points = [[float(v) for v in l.split()[2:5]] for l in lines if l.startswith("VRTX ")]
            triangles = [[int(v) - 1 for v in l.split()[1:4]] for l in lines if l.startswith("TRGL ")]
            role = re.search(r"basinmesh_role:(\w+)", block).group(1)
            self.objects.append({"lines": lines, "role": role, "points": np.array(points), "triangles": triangles,
                                 "replaced": False})

    def text(self):
        out = []
        for o in self.objects:
            if o["replaced"]:  # a new triangulation: one TFACE
                out += [l for l in o["lines"] if not re.match(r"(VRTX|TRGL|TFACE|END)\b", l)] + ["TFACE"]
                out += [f"VRTX {i + 1} {p[0]!r} {p[1]!r} {p[2]!r}" for i, p in enumerate(o["points"].tolist())]
                out += [f"TRGL {a + 1} {b + 1} {c + 1}" for a, b, c in o["triangles"]]
                out.append("END")
                continue
            points = iter(o["points"].tolist())
            for l in o["lines"]:
                if l.startswith("VRTX "):
                    p = next(points)
                    l = f"VRTX {l.split()[1]} {p[0]!r} {p[1]!r} {p[2]!r}"
                out.append(l)
        return "\n".join(out) + "\n"


def plane_of(points):
    """A point of the plane, its unit normal and two unit axes in it (one horizontal)."""
    centre = points.mean(axis=0)
    normal = np.linalg.svd(points - centre)[2][2]
    along = np.cross(normal, [0.0, 0.0, 1.0])
    along /= np.linalg.norm(along)
    down = np.cross(normal, along)
    return centre, normal, along, down


def retriangulate(o, n_along, n_down):
    """The surface replaced by a regular grid of triangles over the rectangle that holds it in its plane."""
    centre, normal, along, down = plane_of(o["points"])
    local = (o["points"] - centre) @ np.stack([along, down]).T
    lo, hi = local.min(axis=0), local.max(axis=0)
    pts = [centre + along * (lo[0] + (hi[0] - lo[0]) * i / n_along) + down * (lo[1] + (hi[1] - lo[1]) * j / n_down)
           for j in range(n_down + 1) for i in range(n_along + 1)]
    tris = []
    for j in range(n_down):
        for i in range(n_along):
            a = j * (n_along + 1) + i
            tris += [[a, a + 1, a + n_along + 2], [a, a + n_along + 2, a + n_along + 1]]
    o["points"], o["triangles"], o["replaced"] = np.array(pts), tris, True
    return centre, normal


def border_vertices(o):
    edges = {}
    for t in o["triangles"]:
        for k in range(3):
            e = tuple(sorted((t[k], t[(k + 1) % 3])))
            edges[e] = edges.get(e, 0) + 1
    return sorted({v for e, n in edges.items() if n == 1 for v in e})


def unseal(ts_path, gap):
    """Every fault and side surface triangulated on its own grid; the horizon border vertices that lie on a
    fault (and on no side) moved off it by `gap` along its normal."""
    ts = TSurf(ts_path.read_text())
    planes = {}
    for o in ts.objects:
        if o["role"] in ("fault", "boundary"):
            planes[id(o)] = (o["role"],) + retriangulate(o, 7, 3)
    moved = 0
    for o in ts.objects:
        if o["role"] != "horizon":
            continue
        for v in border_vertices(o):
            p = o["points"][v]
            on = [(role, c, n) for role, c, n in planes.values() if abs(np.dot(p - c, n)) < 1e-6]
            if len(on) == 1 and on[0][0] == "fault":
                o["points"][v] = p + gap * on[0][2]
                moved += 1
    ts_path.write_text(ts.text())
    return moved


class Unsealed(TempDirTestCase):
    tmp_prefix = "unsealed"

    def run_yaml(self, name, text):
        wf = self.tmp / name
        wf.write_text(text)
        return subprocess.run([BIN, "run", str(wf)], capture_output=True, text=True, timeout=600)

    def written_basin(self, faults, fold=0):
        ts = self.tmp / "basin.ts"
        r = self.run_yaml("basin.yaml", basin_yaml(ts, faults, fold))
        self.assertEqual(r.returncode, 0, r.stderr)
        return ts

    def test_unsealed_basins_mesh_with_the_exact_volume(self):
        cases = [[(5000, 3000, 0, 60, 120)], [(5000, 3000, 0, 90, 60)],
                 [(2500, 3000, 0, 70, 80), (5000, 3000, 180, 90, 50), (7500, 3000, 0, 60, 120)]]
        for faults in cases:
            with self.subTest(faults=faults):
                ts = self.written_basin(faults)
                moved = unseal(ts, gap=0.5)
                self.assertGreater(moved, 0)
                out = self.tmp / "mesh.vtu"
                r = self.run_yaml("mesh.yaml", mesh_yaml(ts, out))
                self.assertEqual(r.returncode, 0, r.stderr)
                # Every horizon border edge tagged, by distance, and the gaps of 0.5 m closed.
                self.assertRegex(r.stderr, r"horizons [\d,]+ tagged / 0 untagged")
                self.assertRegex(r.stderr, r"by distance, horizons' up to 0\.5 off; ([\d,]+) horizon vertices moved onto "
                                           r"their contact, up to 0\.5")
                sealed = int(re.search(r"([\d,]+) horizon vertices moved", r.stderr).group(1).replace(",", ""))
                self.assertEqual(sealed, moved)
                report = mesh_checker.check(str(out), expect_volume=volume(faults), volume_rtol=1e-9)
                self.assertTrue(report["ok"], report["violations"])

    def test_a_border_on_no_surface_is_refused_when_read(self):
        ts = self.written_basin([(5000, 3000, 0, 60, 120)])
        model = TSurf(ts.read_text())
        model.objects = [o for o in model.objects if o["role"] != "fault"]
        ts.write_text(model.text())
        out = self.tmp / "mesh.vtu"
        r = self.run_yaml("mesh.yaml", mesh_yaml(ts, out))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertRegex(r.stderr, r"horizon H1: a border edge at \([-\d.e+]+, [-\d.e+]+, [-\d.e+]+\) lies on no surface "
                                   r"of the model \(the nearest is boundary \w+, [\d.e+]+ off; an edge of [\d.e+]+ "
                                   r"takes a surface within [\d.e+]+\); [\d,]+ such horizon border edges in all")
        self.assertFalse(out.exists())
        self.assertEqual(sorted(p.name for p in self.tmp.iterdir()), ["basin.ts", "basin.yaml", "mesh.yaml"])


if __name__ == "__main__":
    unittest.main()
