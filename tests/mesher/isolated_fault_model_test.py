"""A fault inside the model at both ends (its trace on a horizon a slit whose two lips meet at the tips),
on a model built here as GOCAD TSurf: a 10 km x 6 km box, flat top and bottom horizons, a middle horizon
cut by a vertical fault whose throw tapers to zero at both tips and away from the fault. The top and
bottom are flat, so the mesh's volume is the box's exactly; it must be valid and conforming."""
import os
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from chain import cgm_workflow, read_gocad  # noqa: E402
import mesh_checker  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from testing import TempDirTestCase  # noqa: E402

BIN = os.environ["BASINMESH_BIN"]
STEP = 200.0  # m between the horizons' vertices
NX, NY = 50, 30  # the box: 10 km x 6 km


def tsurf(name, role, points, triangles):
    lines = ["GOCAD TSurf 1", "HEADER {", f"name:{name}", f"basinmesh_role:{role}", "}", "TFACE"]
    lines += [f"VRTX {i + 1} {x!r} {y!r} {z!r}" for i, (x, y, z) in enumerate(points)]
    lines += [f"TRGL {a + 1} {b + 1} {c + 1}" for a, b, c in triangles]
    return "\n".join(lines + ["END"]) + "\n"


def grid_triangles(index, nx, ny):
    tris = []
    for j in range(ny):
        for i in range(nx):
            a, b, c, d = index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)
            tris += [(a, b, c), (a, c, d)]
    return tris


def horizon(name, z):
    pts = [(i * STEP, j * STEP, z) for j in range(NY + 1) for i in range(NX + 1)]
    return tsurf(name, "horizon", pts, grid_triangles(lambda i, j: j * (NX + 1) + i, NX, NY))


def slit_horizon(name, z, slit_i, j0, j1, throw, radius):
    """Cut along x = slit_i * STEP between rows j0 and j1 (the tips, shared by both sides): the east side's
    vertices on the slit are copies, and the east side sinks by throw, tapered to 0 at the tips and over
    `radius` away from the fault."""
    pts = [(i * STEP, j * STEP, z) for j in range(NY + 1) for i in range(NX + 1)]
    copies = {}
    for j in range(j0 + 1, j1):
        copies[j] = len(pts)
        pts.append((slit_i * STEP, j * STEP, z))

    def sink(x, y):
        along = max(0.0, 1.0 - abs(y - 0.5 * (j0 + j1) * STEP) / (0.5 * (j1 - j0) * STEP))
        away = max(0.0, 1.0 - (x - slit_i * STEP) / radius)
        return throw * along * away

    def index(i, j, east):
        return copies[j] if east and i == slit_i and j in copies else j * (NX + 1) + i

    tris = []
    for j in range(NY):
        for i in range(NX):
            east = i >= slit_i
            a, b, c, d = index(i, j, east), index(i + 1, j, east), index(i + 1, j + 1, east), index(i, j + 1, east)
            tris += [(a, b, c), (a, c, d)]
    moved = []
    east_vertices = {v for t in tris for v in t if pts[v][0] >= slit_i * STEP} - {
        j * (NX + 1) + slit_i for j in copies}
    for v, (x, y, zz) in enumerate(pts):
        moved.append((x, y, zz - sink(x, y)) if v in east_vertices else (x, y, zz))
    return tsurf(name, "horizon", moved, tris)


def rectangle(name, role, corner, u, v, nu, nv):
    """A planar surface: corner + a u + b v for a, b in [0, 1], on an nu x nv grid."""
    pts = [tuple(corner[k] + u[k] * i / nu + v[k] * j / nv for k in range(3)) for j in range(nv + 1)
           for i in range(nu + 1)]
    return tsurf(name, role, pts, grid_triangles(lambda i, j: j * (nu + 1) + i, nu, nv))


def model(slits):
    """Flat top and base, and one horizon between them per slit (j0, j1, throw), 1000 m apart in all."""
    w, d, top, bottom = NX * STEP, NY * STEP, 0.0, -1000.0
    text = horizon("top", top)
    for k, (j0, j1, throw) in enumerate(slits):
        z = top + (bottom - top) * (k + 1) / (len(slits) + 1)
        text += slit_horizon(f"cut{k + 1}", z, 25, j0, j1, throw, 1600.0)
    text += horizon("base", bottom)
    # The fault between its lips and the box sides, each triangulated on its own (no shared vertices).
    j0, j1 = min(s[0] for s in slits), max(s[1] for s in slits)
    text += rectangle("F1", "fault", (25 * STEP, j0 * STEP, bottom + 100), (0, (j1 - j0) * STEP, 0),
                      (0, 0, top - bottom - 200), 7, 3)
    h = top - bottom
    text += rectangle("south", "boundary", (0, 0, bottom), (w, 0, 0), (0, 0, h), 9, 2)
    text += rectangle("north", "boundary", (0, d, bottom), (w, 0, 0), (0, 0, h), 9, 2)
    text += rectangle("west", "boundary", (0, 0, bottom), (0, d, 0), (0, 0, h), 5, 2)
    text += rectangle("east", "boundary", (w, 0, bottom), (0, d, 0), (0, 0, h), 5, 2)
    return text


class IsolatedFault(TempDirTestCase):
    tmp_prefix = "isolated"

    def setUp(self):
        super().setUp()
        self.model = self.tmp / "model.ts"

    def mesh(self, placement, cells):
        out = self.tmp / f"{placement}-{cells[0]}.vtu"
        wf = self.tmp / "wf.yaml"
        wf.write_text(cgm_workflow(read_gocad(self.model), out, cells, placement, name="isolated-fault"))
        r = subprocess.run([BIN, "run", str(wf)], capture_output=True, text=True, timeout=600)
        return r, out

    def test_a_slit_meshes_valid_with_the_box_volume(self):
        # One horizon cut; then two, the fault's tips 400 m further out and its throw larger on the lower one.
        for slits in ([(10, 20, 60.0)], [(10, 20, 60.0), (8, 22, 90.0)]):
            self.model.write_text(model(slits))
            for placement in ("auto", "per_horizon"):
                for cells in ((50, 30), (37, 23)):
                    with self.subTest(slits=slits, placement=placement, cells=cells):
                        r, out = self.mesh(placement, cells)
                        self.assertEqual(r.returncode, 0, r.stderr)
                        report = mesh_checker.check(str(out), expect_volume=10000.0 * 6000.0 * 1000.0,
                                                    volume_rtol=1e-9)
                        self.assertTrue(report["ok"], report["violations"])
                        # The fault is in the mesh, and splits no block: the rock is whole round its tips.
                        self.assertRegex(r.stderr, r"[1-9]\d* fault faces")
                        self.assertEqual(report["statistics"]["cell_data_counts"]["block"], {"0": report["cells"]})

if __name__ == "__main__":
    unittest.main()
