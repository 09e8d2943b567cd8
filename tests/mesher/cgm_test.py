"""The constrained-grid mesher end to end, every mesh judged by the independent checker
(mesh_checker.py: corner Jacobians, face matching, exact volumes) and read back by meshio."""
import json
import math
import os
import re
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mesh_checker  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from testing import TempDirTestCase  # noqa: E402

BIN = os.environ["BASINMESH_BIN"]
SOURCE = Path(os.environ["BASINMESH_SOURCE_DIR"])
SHARED = Path(os.environ.get("BASINMESH_SHARED_DIR", SOURCE.parent / "shared"))
RINGMESH = SHARED / "data" / "ringmesh"
BOX_VOLUME = 7.7623e11  # the box of modelA1-A5 (issue 4)

CHAIN = """
  unfold:   {{ type: unfolders.harmonic,  in: {{ model: read.model }} }}
  grid:     {{ type: gridders.coons,      in: {{ model: unfold.model }}, params: {{ cells: [{ci}, {cj}] }} }}
  match:    {{ type: matchers.nearest,    in: {{ grids: grid.grids }} }}
  map:      {{ type: mappers.barycentric, in: {{ grids: match.grids }} }}
  assemble: {{ type: assemblers.columns,  in: {{ grids: map.grids }} }}
  fill:     {{ type: fillers.tetgen,      in: {{ mesh: assemble.mesh }} }}
  write:    {{ type: writers.vtu,         in: {{ mesh: fill.mesh }}, params: {{ path: {out} }} }}
"""


def synthetic(out, faults, thicknesses, fold, cells=(50, 30)):
    """A workflow text meshing sources.synthetic over the default 10 km x 6 km box."""
    cols = list(zip(*faults)) if faults else [[], [], [], [], []]
    params = (
        f"thicknesses: {list(thicknesses)}, fold_amplitude: {fold}, fault_x: {list(cols[0])}, "
        f"fault_y: {list(cols[1])}, fault_strike: {list(cols[2])}, fault_dip: {list(cols[3])}, "
        f"fault_throw: {list(cols[4])}"
    )
    return (
        "basinmesh: 1\nname: cgm-test\nstages:\n"
        f"  read: {{ type: sources.synthetic, params: {{ {params} }} }}\n" + CHAIN.format(ci=cells[0], cj=cells[1], out=out)
    )


def synthetic_volume(faults, thicknesses):
    """Box area x thickness, less each dipping fault's heave strip (a north-south fault across the box)."""
    area = 10000.0 * 6000.0
    for _, _, strike, dip, throw in faults:
        assert strike % 180 == 0, "the formula is for north-south faults"
        area -= 6000.0 * throw / math.tan(math.radians(dip)) if dip < 90 else 0.0
    return area * sum(thicknesses)


class Mesher(TempDirTestCase):
    tmp_prefix = "cgm"

    def run_text(self, text, *args, env=None):
        wf = self.tmp / "wf.yaml"
        wf.write_text(text)
        return subprocess.run([BIN, "run", str(wf), *args], capture_output=True, text=True, timeout=600, env=env)

    def check(self, vtu, volume, rtol):
        """The checker's verdict (validity, conformity, volume); returns its statistics."""
        report = mesh_checker.check(str(vtu), expect_volume=volume, volume_rtol=rtol)
        self.assertTrue(report["ok"], report["violations"])
        return report["statistics"]

    def mesh_synthetic(self, faults, thicknesses=(250, 300, 200, 350), fold=0, rtol=1e-6, **kw):
        """Without a fold every face is planar, so the volume is exact; a fold costs the
        bilinear faces' chord error on the curved horizons."""
        out = self.tmp / "mesh.vtu"
        r = self.run_text(synthetic(out, faults, thicknesses, fold=fold, **kw))
        self.assertEqual(r.returncode, 0, r.stderr)
        return self.check(out, synthetic_volume(faults, thicknesses), rtol)

    def test_synthetic_without_faults_is_all_hexahedra(self):
        report = self.mesh_synthetic([], fold=80)  # both sides of each column follow the same fold
        self.assertEqual(report["cells_by_type"], {"hexahedron": 50 * 30 * 4})

    def test_synthetic_folded_and_faulted(self):
        report = self.mesh_synthetic([(5000, 3000, 0, 60, 120)], fold=80, rtol=1e-5)
        self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.9)

    def test_synthetic_vertical_fault(self):
        report = self.mesh_synthetic([(5000, 3000, 0, 90, 60)])
        self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.9)

    def test_synthetic_dipping_fault(self):
        report = self.mesh_synthetic([(5000, 3000, 0, 60, 120)])
        self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.9)

    def test_synthetic_three_faults(self):
        faults = [(2500, 3000, 0, 70, 80), (5000, 3000, 180, 90, 50), (7500, 3000, 0, 60, 120)]
        report = self.mesh_synthetic(faults, cells=(80, 40))
        self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.85)

    def ringmesh(self, name):
        path = RINGMESH / f"{name}.ml"
        if not path.exists():
            self.skipTest(f"{path} is absent (../shared not beside the checkout)")
        return path

    def test_modelA1_every_cell_a_hexahedron_and_the_box_volume(self):
        out = self.tmp / "a1.vtu"
        r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA1")), str(out)], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        report = self.check(out, BOX_VOLUME, 1e-3)
        self.assertEqual(report["cells_by_type"], {"hexahedron": 100 * 100 * 4})

    def test_modelA2_conforming_across_faults_and_hex_dominant(self):
        out = self.tmp / "a2.vtu"
        r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA2")), str(out)], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        report = self.check(out, BOX_VOLUME, 1e-3)
        self.assertGreaterEqual(report["hex_fraction_by_count"], 0.75)
        self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.90)
        import meshio

        m = meshio.read(out)
        counts = {}
        for block in m.cells:
            counts[block.type] = counts.get(block.type, 0) + len(block.data)
        self.assertEqual(counts, report["cells_by_type"])
        # The same bytes whatever the thread count (same file name: the VTU names its faces file).
        (self.tmp / "one").mkdir()
        again = self.tmp / "one" / "a2.vtu"
        r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA2")), str(again), "--threads", "1"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(out.read_bytes(), again.read_bytes())

    def test_modelA4_a_fault_ending_inside_the_model(self):
        # F1 ends inside the model, its tip 3 km apart between horizons: each horizon takes the part
        # of the chain its trace reaches; near the tip crossing lips are welded. At the default
        # 100 x 100, F2's trace moves 1.7 km along the south side between horizons, past ten of its
        # Coons neighbours: the border nodes between it and the corner are spread again over the
        # whole stretch (before, they kept their places and the quad next to it folded). At 60 and
        # 110 a column F1 cuts near its tip is so sheared that its centre sees a face from behind
        # (the apex is then the deepest point of its kernel); at 90 a wedge extruded along F1
        # inverts (that column is then cut from one apex too). All three were refused before.
        for cells in ("[50,50]", "[60,60]", "[90,90]", "[100,100]", "[110,110]"):
            out = self.tmp / f"a4-{cells[1:-1].replace(',', 'x')}.vtu"
            r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA4")), str(out), "--set", f"grid.cells={cells}"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("fill: no cavities: the mesh passes through", r.stderr)  # shared: no fault bands
            report = self.check(out, BOX_VOLUME, 1e-3)
            self.assertGreaterEqual(report["hex_fraction_by_count"], 0.75, cells)
            self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.90, cells)
            self.assertGreater(report["scaled_jacobian"]["hexahedron"]["min"], 0.2, cells)

    def test_modelA2_every_node_lies_on_its_horizon(self):
        """Each hexahedron's top corners on its upper horizon, bottom corners on its lower one (so it lies
        between its two horizons), within 1e-6 of the model's size: distances to the model's own
        triangles, found by VTK's cell locator."""
        import numpy as np
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy

        model = self.ringmesh("modelA2")
        out, surfaces = self.tmp / "a2.vtu", self.tmp / "a2.vtp"
        for args in (["mesh", str(model), str(out)], ["convert", str(model), str(surfaces)]):
            r = subprocess.run([BIN, *args], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
        mesh = mesh_checker.read_vtu(str(out))
        layer = mesh.cell_data["layer"].astype(int)
        on = {}  # horizon -> point ids
        # Hexahedra only: the wedges that fault cells are cut into lie sideways.
        for vtk_type, lower, upper in ((12, range(0, 4), range(4, 8)),):
            ids = np.nonzero(mesh.types == vtk_type)[0]
            width = 8 if vtk_type == 12 else 6
            conn = np.stack([mesh.connectivity[mesh.offsets[c]:mesh.offsets[c] + width] for c in ids])
            for corners, shift in ((lower, 1), (upper, 0)):
                for k in np.unique(layer[ids]):
                    rows = conn[layer[ids] == k]
                    on.setdefault(int(k) + shift, set()).update(rows[:, list(corners)].ravel().tolist())
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(str(surfaces))
        reader.Update()
        polys = reader.GetOutput()
        surface = vtk_to_numpy(polys.GetCellData().GetArray("surface"))
        diagonal = float(np.linalg.norm(mesh.points.max(axis=0) - mesh.points.min(axis=0)))
        worst = 0.0
        for horizon, points in sorted(on.items()):
            keep = vtk.vtkIdList()
            for c in np.nonzero(surface == horizon)[0]:
                keep.InsertNextId(int(c))
            piece = vtk.vtkPolyData()
            piece.SetPoints(polys.GetPoints())
            piece.Allocate(keep.GetNumberOfIds())
            for c in range(keep.GetNumberOfIds()):
                cell = polys.GetCell(keep.GetId(c))
                if cell.GetCellType() == vtk.VTK_TRIANGLE:  # the border lines carry a surface index too
                    piece.InsertNextCell(cell.GetCellType(), cell.GetPointIds())
            locator = vtk.vtkCellLocator()
            locator.SetDataSet(piece)
            locator.BuildLocator()
            closest, cell_id, sub_id, d2 = [0.0, 0.0, 0.0], vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
            for p in points:
                locator.FindClosestPoint(mesh.points[p].tolist(), closest, cell_id, sub_id, d2)
                worst = max(worst, float(d2) ** 0.5)
        self.assertEqual(sorted(on), list(range(5)))
        self.assertLessEqual(worst / diagonal, 1e-6, f"a node lies {worst} m off its horizon")

    def test_quality_report_agrees_with_the_checker(self):
        """analyzers.quality's counts, fractions and hexahedron Jacobians against the independent checker;
        a flat, unfaulted box gives perfect grids (orthogonality 1, vertical columns)."""
        import json

        out, report = self.tmp / "box.vtu", self.tmp / "box.json"
        text = synthetic(out, [], (200, 300), fold=0, cells=(20, 12))
        text = text.replace("in: {{ mesh: fill.mesh }}".replace("{{", "{").replace("}}", "}"),
                            "in: { mesh: quality.mesh }")
        text += ("  quality: { type: analyzers.quality, in: { mesh: fill.mesh, grids: map.grids } }\n"
                 f"  report: {{ type: writers.quality, in: {{ report: quality.report }}, params: {{ path: {report} }} }}\n")
        r = self.run_text(text)
        self.assertEqual(r.returncode, 0, r.stderr)
        q = json.loads(report.read_text())
        metrics = {m["name"]: m for m in q["metrics"]}
        self.assertEqual(q["scalars"]["cells"], 20 * 12 * 2)
        self.assertEqual(q["scalars"]["inverted_cells"], 0)
        self.assertAlmostEqual(q["scalars"]["volume"], 1e4 * 6e3 * 500, delta=1e-3)
        for name in ("scaled_jacobian.hexahedron", "orthogonality"):
            self.assertAlmostEqual(metrics[name]["min"], 1.0, delta=1e-12, msg=name)
        for name in ("column_tilt", "xy_angle_deviation", "face_non_orthogonality"):
            self.assertLess(metrics[name]["max"], 1e-6, name)
        self.assertEqual(sum(metrics["scaled_jacobian.hexahedron"]["histogram"]["counts"]), 480)
        # On modelA2, the same numbers as the independent checker.
        a2, a2_report = self.tmp / "a2.vtu", self.tmp / "a2.csv"
        wf = (SOURCE / "workflows" / "cgm.yaml").read_text()
        wf += f"  report: {{ type: writers.quality, in: {{ report: quality.report }}, params: {{ path: {a2_report} }} }}\n"
        r = self.run_text(wf, "--set", f"read.path={self.ringmesh('modelA2')}", "--set", f"write.path={a2}")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = {line.split(",")[0]: line.split(",") for line in a2_report.read_text().splitlines()[1:]}
        checked = mesh_checker.check(str(a2))["statistics"]
        self.assertAlmostEqual(float(rows["scaled_jacobian.hexahedron"][3]),
                               checked["scaled_jacobian"]["hexahedron"]["min"], delta=1e-9)
        self.assertEqual(int(rows["scaled_jacobian.hexahedron"][2]), checked["cells_by_type"]["hexahedron"])
        # The two-point flux error, face by face from the VTU: count, mean and worst agree.
        errors = mesh_checker.two_point_flux_errors(mesh_checker.read_vtu(str(a2)))
        tpfa = rows["tpfa_flux_error"]
        self.assertEqual(int(tpfa[2]), len(errors))
        self.assertAlmostEqual(float(tpfa[8]), float(errors.mean()), delta=1e-9)
        self.assertAlmostEqual(float(tpfa[9]), float(errors.max()), delta=1e-9)
        self.assertLess(float(errors.mean()), 0.5)  # most faces of a hex-dominant mesh are near-orthogonal
        # On the flat box every face is orthogonal: no error at all.
        self.assertLess(metrics["tpfa_flux_error"]["max"], 1e-9)

    def test_quality_floor_counts_as_an_independent_reader_and_refuses_writing_nothing(self):
        """The sample basin: analyzers.quality's cells under the floor (scaled Jacobian in Verdict's convention,
        0.05, hexahedra 0.3) are the cells the independent checker finds under it; below_floor: refuse fails the
        run naming the worst cell, where and why, and the VTU is not written."""
        import json
        import numpy as np

        out, report = self.tmp / "sample.vtu", self.tmp / "sample.json"
        wf = (SOURCE / "workflows" / "cgm.yaml").read_text()
        wf += f"  report: {{ type: writers.quality, in: {{ report: quality.report }}, params: {{ path: {report} }} }}\n"
        sample = ("--set", f"read.path={SOURCE / 'share' / 'models' / 'sample-basin.ts'}")
        r = self.run_text(wf, *sample, "--set", f"write.path={out}")
        self.assertEqual(r.returncode, 0, r.stderr)
        mesh = mesh_checker.read_vtu(str(out))
        under = 0
        for t in np.unique(mesh.types):
            cells = np.flatnonzero(mesh.types == t)
            k = int(mesh.offsets[cells[0] + 1] - mesh.offsets[cells[0]])
            nodes = mesh.connectivity[mesh.offsets[cells][:, None] + np.arange(k)]
            sj = mesh_checker.corner_scaled_jacobians(mesh.points[nodes], int(t)).min(axis=1)
            under += int((sj < (0.3 if int(t) == mesh_checker.HEXAHEDRON else 0.05)).sum())
        scalars = json.loads(report.read_text())["scalars"]
        self.assertGreater(under, 0)  # the sample basin's fault cells: what the floor is there to show
        self.assertEqual(scalars["cells_below_floor"], under)
        self.assertIn(f"warning: {under} cells under the quality floor (", r.stderr)
        refused = self.tmp / "refused.vtu"
        r = self.run_text(wf, *sample, "--set", f"write.path={refused}", "--set", "quality.below_floor=refuse")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertRegex(r.stderr, rf"{under} cells under the quality floor \(.*\); the worst: \w+ \d+ \(layer \d+, "
                                   r"block \d+, k \d+\) at \(.*\): scaled Jacobian \S+ under the floor 0\.05: .*; "
                                   r"nothing written")
        self.assertFalse(refused.exists())

    def test_smoothing_keeps_the_mesh_valid_and_the_solvers_agree(self):
        """smoothers.laplacian between map and assemble on modelA2: every weighting gives a valid,
        conforming mesh; conjugate-gradient, multigrid and Gauss-Seidel solves agree with the direct one;
        the result is the same for any thread count."""
        import numpy as np

        wf = (SOURCE / "workflows" / "cgm.yaml").read_text()
        wf = wf.replace("layerers.stratigraphic, in: { grids: map.grids }",
                        "layerers.stratigraphic, in: { grids: smooth.grids }")
        wf += "  smooth: { type: smoothers.laplacian, in: { grids: map.grids } }\n"
        self.assertIn("layerers.stratigraphic, in: { grids: smooth.grids }", wf)
        points = {}
        for weights, solver, threads in [("uniform", "direct", "2"), ("mean_value", "direct", "2"),
                                         ("cotangent", "direct", "2"), ("cotangent", "direct", "1"),
                                         ("cotangent", "conjugate_gradient", "2"), ("cotangent", "gauss_seidel", "2"),
                                         ("cotangent", "multigrid", "2"), ("cotangent", "multigrid", "1"),
                                         ("mean_value", "multigrid", "2")]:
            out = self.tmp / f"{weights}-{solver}-{threads}" / "a2.vtu"
            out.parent.mkdir()
            r = self.run_text(wf, "--set", f"read.path={self.ringmesh('modelA2')}", "--set", f"write.path={out}",
                              "--set", f"smooth.weights={weights}", "--set", f"smooth.solver={solver}",
                              "--threads", threads)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.check(out, BOX_VOLUME, 1e-3)
            points[(weights, solver, threads)] = out
        for solver in ("direct", "multigrid"):
            same = [points[("cotangent", solver, t)].read_bytes() for t in ("1", "2")]
            self.assertEqual(same[0], same[1], solver)
        direct = mesh_checker.read_vtu(str(points[("cotangent", "direct", "2")])).points
        # The iterative solvers stop at a relative residual of 1e-8; Gauss-Seidel's error is far larger than its
        # residual (the smoothest error mode shrinks little per sweep and barely shows in the residual), hence
        # its wider bound.
        for solver, bound in (("conjugate_gradient", 1e-3), ("multigrid", 1e-3), ("gauss_seidel", 0.05)):
            other = mesh_checker.read_vtu(str(points[("cotangent", solver, "2")])).points
            self.assertLess(float(np.abs(other - direct).max()), bound, solver)
        # Mean-value weights (not symmetric: BiCGSTAB) at the same residual: 1.5e-3 measured.
        mean_value = [mesh_checker.read_vtu(str(points[("mean_value", s, "2")])).points for s in ("direct", "multigrid")]
        self.assertLess(float(np.abs(mean_value[0] - mean_value[1]).max()), 5e-3, "mean_value multigrid")

    def test_aligned_borders_and_uniform_weights_give_vertical_columns(self):
        """workflows/cgm-optimised.yaml on modelA1 (vertical box sides, no fault): the aligner brings the
        border columns to vertical, the uniform smoother the interior ones; validity is kept. On modelA2
        the columns lean with the faults near them, but the mesh stays valid and conforming."""
        import json

        wf = (SOURCE / "workflows" / "cgm-optimised.yaml").read_text()
        cases = (("modelA1", 0.05, "constant", "fixed"), ("modelA1", 1e-3, "dichotomy", "fixed"),
                 ("modelA2", None, "constant", "fixed"), ("modelA2", None, "dichotomy", "free"))
        iterations = {}
        for name, tilt, rule, neighbours in cases:
            out, report = self.tmp / f"{name}-{rule}.vtu", self.tmp / f"{name}-{rule}.json"
            text = wf + f"  report: {{ type: writers.quality, in: {{ report: quality.report }}, params: {{ path: {report} }} }}\n"
            r = self.run_text(text, "--set", f"read.path={self.ringmesh(name)}", "--set", f"write.path={out}",
                              "--set", f"align.step_rule={rule}", "--set", f"smooth.fault_neighbours={neighbours}")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.check(out, BOX_VOLUME, 1e-3)
            metrics = {m["name"]: m for m in json.loads(report.read_text())["metrics"]}
            iterations[(name, rule)] = int(re.search(r"align: (\d+) iterations", r.stderr).group(1))
            if tilt is not None:
                self.assertLess(metrics["column_tilt"]["max"], tilt)
                self.assertGreater(metrics["orthogonality"]["min"], 0.9)
        # The paper's variable step (dichotomy) needs fewer iterations than its constant q = 0.5.
        for name in ("modelA1", "modelA2"):
            self.assertLess(iterations[(name, "dichotomy")], iterations[(name, "constant")], name)

    def test_models_projection_unfolder_stands_the_columns_upright(self):
        """workflows/cgm.yaml with unfolders.projection: on modelA1 (no fault, vertical box sides) a
        grid node stands at one plan position on every horizon, so every column is vertical; modelA2
        meshes with the shared placement too (its north side bends by 6 mm in plan, which the
        projection keeps: the grid's border nodes between its samples stand that chord error off the
        border, and the mapper puts them on it)."""
        text = (SOURCE / "workflows" / "cgm.yaml").read_text().replace("unfolders.harmonic,  ", "unfolders.projection,")
        text += "  report:   { type: writers.quality, in: { report: quality.report }, params: { path: report.json } }\n"
        for name, tilt in (("modelA1", 1e-9), ("modelA2", None)):
            out, report = self.tmp / f"{name}.vtu", self.tmp / f"{name}.json"
            r = self.run_text(text, "--set", f"read.path={self.ringmesh(name)}", "--set", f"write.path={out}", "--set",
                              f"report.path={report}")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("horizons projected", r.stderr)
            stats = self.check(out, BOX_VOLUME, 1e-3)
            metrics = {m["name"]: m for m in json.loads(report.read_text())["metrics"]}
            if tilt is not None:
                self.assertLess(metrics["column_tilt"]["max"], tilt)
            else:
                self.assertGreaterEqual(stats["hex_fraction_by_volume"], 0.9)

    def test_models_the_mesher_cannot_handle_yet_are_refused_clearly(self):
        cases = {
            # f3 ends on f1: sewn, flattened and matched (test_fault_junction in tests/unfolders). With the default placement
            # the junction moves 3 km along f1 between horizons, which one grid line cannot follow.
            "modelA5": (["--set", "match.placement=shared"], "stage 'match' (matchers.nearest) failed: horizon "
                        "box_top: following the shared fault chains folds quad", "try other cells, or placement: "
                        "per_horizon"),
            # With per_horizon it meshes (test_bands_mesh_faults_that_meet). At 90 x 90 no node of f1's
            # chain on h2 can take f3's junction: without the matcher's refinement f3's chain ends on the
            # nearest one, 1.7 grid steps back along f3's strike, which the fault bands refuse.
            "modelA5 per_horizon": (["--set", "match.placement=per_horizon", "--set", "grid.cells=[90,90]", "--set",
                                     "match.max_refinements=0"],
                                    "stage 'assemble' (assemblers.columns) failed: fault f3 on horizon h2: its "
                                    "trace turns back along the strike", "not supported in fault bands yet"),
        }
        for name, (args, message, tail) in cases.items():
            out = self.tmp / f"{name.split()[0]}.vtu"
            r = subprocess.run([BIN, "mesh", str(self.ringmesh(name.split()[0])), str(out), *args], capture_output=True,
                               text=True)
            self.assertEqual(r.returncode, 1, name)
            self.assertIn(message, r.stderr, name)
            self.assertIn(tail, r.stderr, name)
            self.assertFalse(out.exists(), name)



class FaultBands(TempDirTestCase):
    """matchers.nearest placement: per_horizon (the paper's): each horizon's fault path on its own
    nearest grid line, so the walls move between horizons and the columns stay vertical; the
    columns a fault crosses inside a layer are filled by TetGen (assemblers.columns' fault bands)."""

    tmp_prefix = Mesher.tmp_prefix
    run_text, check, ringmesh = Mesher.run_text, Mesher.check, Mesher.ringmesh

    def layers_and_sides(self, vtu, faults, thicknesses):
        """Every cell between its own two horizons on its own side of each (north-south, planar)
        fault, and one block per side: computed from the synthetic basin's definition."""
        import meshio
        import numpy as np

        m = meshio.read(vtu)
        tops = -1000.0 - np.concatenate([[0.0], np.cumsum(thicknesses)])
        for b, block in enumerate(m.cells):
            centres = m.points[block.data].mean(axis=1)
            layer = m.cell_data["layer"][b].astype(int)
            shift = np.zeros(len(centres))
            for x, _, strike, dip, throw in faults:
                east = strike % 360 == 0  # the hanging wall lies right of the strike: east for 0, west for 180
                trace = x + (1 if east else -1) * (-1000.0 - centres[:, 2]) / math.tan(math.radians(dip))
                hanging = centres[:, 0] > trace if east else centres[:, 0] < trace
                shift -= np.where(hanging, throw, 0.0)
            lo, hi = tops[layer + 1] + shift, tops[layer] + shift
            outside = np.flatnonzero((centres[:, 2] < lo - 1e-6) | (centres[:, 2] > hi + 1e-6))
            self.assertEqual(len(outside), 0, f"{block.type} cells outside their layer: {centres[outside[:3]]}")

    @staticmethod
    def in_bands(out, faults, cells=(50, 30)):
        """The synthetic workflow (4 flat layers) with placement per_horizon."""
        return synthetic(out, faults, (250, 300, 200, 350), fold=0, cells=cells).replace(
            "matchers.nearest,    in: { grids: grid.grids }", "matchers.nearest,    in: { grids: grid.grids }, "
            "params: { placement: per_horizon }")

    def run_in_bands(self, out, faults, *args, cells=(50, 30), env=None):
        return self.run_text(self.in_bands(out, faults, cells), *args, env=env)

    def mesh_in_bands(self, faults, volume, rtol):
        """sources.synthetic (4 layers, flat) meshed with placement per_horizon; the checker's statistics."""
        out = self.tmp / "mesh.vtu"
        r = self.run_in_bands(out, faults)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("tetrahedra in the cavities", r.stderr)
        return out, self.check(out, volume, rtol)

    def test_bands_dipping_fault_vertical_columns_exact_volume(self):
        faults = [(5000, 3000, 0, 60, 120)]
        out, report = self.mesh_in_bands(faults, synthetic_volume(faults, (250, 300, 200, 350)), 1e-9)
        # Away from the fault every column is vertical: the hexahedra are perfect boxes.
        self.assertGreater(report["cells_by_type"]["hexahedron"], 5000)
        self.assertGreater(report["scaled_jacobian"]["hexahedron"]["min"], 0.999)
        self.assertGreater(report["cells_by_type"]["tetra"], 0)
        # The cells around the band stay hexahedra: a pyramid on each face they share with it.
        self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.94)
        self.layers_and_sides(out, faults, (250, 300, 200, 350))

    def test_bands_three_faults(self):
        faults = [(2500, 3000, 0, 70, 80), (5000, 3000, 180, 90, 50), (7500, 3000, 0, 60, 120)]
        out = self.tmp / "mesh.vtu"
        r = self.run_in_bands(out, faults, cells=(80, 40))
        self.assertEqual(r.returncode, 0, r.stderr)
        report = self.check(out, synthetic_volume(faults, (250, 300, 200, 350)), 1e-9)
        self.assertGreater(report["scaled_jacobian"]["hexahedron"]["min"], 0.999)
        self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.85)
        self.layers_and_sides(out, faults, (250, 300, 200, 350))

    def test_bands_oblique_fault(self):
        # The heave strip is 6000 / cos(20 deg) long across the box.
        heave = 120 / math.tan(math.radians(60)) * 6000 / math.cos(math.radians(20))
        _, report = self.mesh_in_bands([(5000, 3000, 20, 60, 120)], (60e6 - heave) * 1100, 1e-5)
        self.assertGreater(report["scaled_jacobian"]["hexahedron"]["min"], 0.999)

    def test_bands_model_a2_both_placements(self):
        """Both placements of matchers.nearest (docs/DESIGN.md §5) on modelA2: valid, conforming, the box volume; per
        horizon the hexahedra stay near-perfect (vertical columns) at the cost of the bands' tets."""
        fractions = {}
        for placement in ("shared", "per_horizon"):
            out = self.tmp / placement / "a2.vtu"
            out.parent.mkdir()
            r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA2")), str(out), "--set",
                                f"match.placement={placement}"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            report = self.check(out, BOX_VOLUME, 1e-3)
            fractions[placement] = report["hex_fraction_by_volume"]
            if placement == "per_horizon":
                self.assertGreater(report["scaled_jacobian"]["hexahedron"]["min"], 0.95)
                self.assertGreaterEqual(report["hex_fraction_by_volume"], 0.75)
                (self.tmp / "again").mkdir()
                again = self.tmp / "again" / "a2.vtu"
                r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA2")), str(again), "--set",
                                    "match.placement=per_horizon", "--threads", "1"], capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertEqual(out.read_bytes(), again.read_bytes())
        self.assertGreater(fractions["shared"], fractions["per_horizon"])

    def test_bands_model_a2_coarse_and_fine_grids(self):
        """The paper's placement on modelA2 away from the default resolution: valid, conforming, the box
        volume. At 40 and 50 cells a side two faces of one band cell carried pyramids whose apexes crossed
        (or an apex crossed the fault): TetGen was given a surface that intersects itself and failed. At
        150 TetGen 1.5.0 asserted in its boundary recovery when it cut the box sides' polygons itself; it
        fills our triangles of them with its default tolerance. Where it still fails on a part (a flat
        tetrahedron, at 200 with earlier grids) the filler falls back to the polygons, then to a tighter
        tolerance; which it needed is printed, not asserted: it turns on rounding."""
        for cells in ("[40,40]", "[50,50]", "[150,150]", "[200,200]"):
            out = self.tmp / f"a2-{cells[1:-1].replace(',', 'x')}.vtu"
            r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA2")), str(out), "--set",
                                "match.placement=per_horizon", "--set", f"grid.cells={cells}"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            print(cells, [line for line in r.stderr.splitlines() if "TetGen failed on" in line], file=sys.stderr)
            report = self.check(out, BOX_VOLUME, 1e-3)
            self.assertGreater(report["scaled_jacobian"]["hexahedron"]["min"], 0.95, cells)

    def test_bands_model_a5_wider_angle_then_a_face_tetgen_splits_is_filled_again(self):
        """modelA5 at 126 cells a side: with max_angle 160 fault f1's chain keeps a gap on box_top after 8 grid
        lines inserted; the matcher warns and matches again with max_angle 170 (wider_angles). Then TetGen, given
        our triangles, put a point of its own on a face the bands share with a pyramid despite -Y, which left 7
        hanging nodes and an open seam that every cell check passed; the filler refuses that output and fills the
        part again from the box sides' polygons: valid, conforming, the box volume. Without wider angles the run is
        refused at the gap, writing nothing."""
        out = self.tmp / "a5-126.vtu"
        mesh = [BIN, "mesh", str(self.ringmesh("modelA5")), str(out), "--set", "grid.cells=[126,126]"]
        r = subprocess.run(mesh, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("fault f1 leaves a gap between matched nodes (45,50) and (42,51)", r.stderr)
        self.assertIn("matched again with max_angle 170 (flatter quads)", r.stderr)
        self.assertIn("1 parts TetGen failed on filled again from the box sides' polygons", r.stderr)
        self.check(out, BOX_VOLUME, 1e-3)
        out.unlink()
        r = subprocess.run(mesh + ["--set", "match.wider_angles=[]"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("stage 'match' (matchers.nearest) failed: horizon box_top: fault f1 leaves a gap between "
                      "matched nodes (45,50) and (42,51)", r.stderr)
        self.assertFalse(out.exists())

    def test_bands_orthogonality_optimizer(self):
        """optimizers.orthogonality (Pironneau's steepest descent, docs/REFERENCES.md, with the Armijo rule) between map and
        assemble: the columns' tilt falls, the corners' does not rise, the mesh stays valid and
        conforming with the model's volume, and the same bytes come out at 1 and 2 threads."""
        text = self.in_bands("OUT", [(5000, 3000, 20, 60, 120)]).replace(
            "assemble: { type: assemblers.columns,  in: { grids: map.grids } }",
            "orthogonalize: { type: optimizers.orthogonality, in: { grids: map.grids } }\n"
            "  assemble: { type: assemblers.columns,  in: { grids: orthogonalize.grids } }")
        heave = 120 / math.tan(math.radians(60)) * 6000 / math.cos(math.radians(20))
        outs = []
        for threads in ("1", "2"):
            out = self.tmp / threads / "mesh.vtu"  # one name: the VTU names its faces file
            out.parent.mkdir()
            r = self.run_text(text.replace("OUT", str(out)), "--threads", threads)
            self.assertEqual(r.returncode, 0, r.stderr)
            sums = re.search(r"sum of corner terms (\S+) -> (\S+), of column terms (\S+) -> (\S+) ", r.stderr)
            corners_before, corners_after, columns_before, columns_after = map(float, sums.groups())
            self.assertLess(corners_after, corners_before)
            self.assertLess(columns_after, 0.99 * columns_before)  # most of the sum: the fault's pillars, which stay
            self.check(out, (60e6 - heave) * 1100, 1e-5)
            outs.append(out.read_bytes())
        self.assertEqual(outs[0], outs[1])

    def with_and_without_optimizer(self, name):
        """workflows/cgm-per-horizon.yaml on a model with and without its optimizer: the quality
        metrics of each run by name, after checking each mesh (the box volume, no cell inverted)."""
        model = self.ringmesh(name)
        text = (SOURCE / "workflows" / "cgm-per-horizon.yaml").read_text() + (
            "  report:        { type: writers.quality, in: { report: quality.report }, params: { path: report.json } }\n")
        metrics = {}
        for skip in ([], ["--skip", "orthogonalize"]):
            out = self.tmp / f"{name}{len(skip)}.vtu"
            report = self.tmp / f"{name}{len(skip)}.json"
            r = self.run_text(text, "--set", f"read.path={model}", "--set", f"write.path={out}", "--set",
                              f"report.path={report}", *skip)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.check(out, BOX_VOLUME, 1e-3)
            quality = json.loads(report.read_text())
            self.assertEqual(quality["scalars"]["inverted_cells"], 0)
            metrics[bool(skip)] = {m["name"]: m for m in quality["metrics"]}
        return metrics[True], metrics[False]

    def test_bands_orthogonality_optimizer_on_model_a2(self):
        """workflows/cgm-per-horizon.yaml on modelA2 against the same run without its optimizer: the
        grid's orthogonality (worst quad, P5, mean) and the columns' tilt (mean, P95) better, no cell
        inverted, the box volume (issue 5's must-show, per horizon). Without the optimizer the worst
        quad is above 0.5: the matcher no longer moves the far end of a grid edge onto a crossing
        its nearer end, just matched, already stands on (that made a quad a triangle: 0.37)."""
        plain, optimised = self.with_and_without_optimizer("modelA2")
        self.assertGreater(plain["orthogonality"]["min"], 0.5)
        self.assertGreater(optimised["orthogonality"]["min"], plain["orthogonality"]["min"] + 0.02)
        self.all_better(plain, optimised)

    def test_bands_orthogonality_optimizer_on_model_a4(self):
        """The same on modelA4, which the bands mesh since its crossing lips are rebuilt. With the
        columns weighed 10 times the corners and no guard the orthogonality's P5 and mean got worse
        there (P5 0.9883 -> 0.9842); with the defaults every measure gets better."""
        plain, optimised = self.with_and_without_optimizer("modelA4")
        self.all_better(plain, optimised)

    def test_bands_orthogonality_optimizer_on_model_a5(self):
        """The same on modelA5 (f3 ends on f1), which the bands mesh since they follow a junction
        line. Without the guard, a smoothed |tan| for the columns down to 0.06 degrees (tilt_epsilon
        1e-3) let the columns' tilt P95 rise there (4.4988 -> 4.5011 degrees); the guard bounds
        every column edge under the 95th percentile by it, and every measure gets better."""
        plain, optimised = self.with_and_without_optimizer("modelA5")
        self.assertGreater(optimised["orthogonality"]["min"], plain["orthogonality"]["min"] + 0.1)
        self.all_better(plain, optimised)

    def all_better(self, plain, optimised):
        """Issue 5's must-show: the worst quad, the 5th percentile and the mean of orthogonality up,
        the columns' mean and 95th percentile of tilt down, within the issue's bounds."""
        for quantity in ("min", "p5", "mean"):
            self.assertGreater(optimised["orthogonality"][quantity], plain["orthogonality"][quantity], quantity)
        for quantity in ("mean", "p95"):
            self.assertLess(optimised["column_tilt"][quantity], plain["column_tilt"][quantity], quantity)
        self.assertLess(optimised["column_tilt"]["p95"], 10)
        self.assertLess(optimised["xy_angle_deviation"]["mean"], 10)
        self.assertGreater(optimised["scaled_jacobian.hexahedron"]["min"], 0.2)

    def test_bands_folded_optimizer_betters_every_measure(self):
        """Folded basins (300 m) with the paper's placement, one oblique dipping fault and three
        faults (issue 5's must-show on synthetic basins): with the guard (the default) the worst
        quad, the 5th percentile and the mean of orthogonality and the columns' mean and 95th
        percentile of tilt are all better than without the optimizer. Without it (guard false)
        the descent trades: it straightens the worst quads beside a fault by bending their
        neighbours and tilting their columns, and the 5th percentile falls on both."""
        oblique = [(5000, 3000, 20, 60, 120)]
        three = [(2500, 3000, 0, 70, 80), (5000, 3000, 180, 90, 50), (7500, 3000, 0, 60, 120)]
        heave = 120 / math.tan(math.radians(60)) * 6000 / math.cos(math.radians(20))  # across the box
        volumes = {0: (60e6 - heave) * 1100, 1: synthetic_volume(three, (250, 300, 200, 350))}
        for case, faults in enumerate((oblique, three)):
            text = synthetic("OUT", faults, (250, 300, 200, 350), fold=300).replace(
                "matchers.nearest,    in: { grids: grid.grids }",
                "matchers.nearest,    in: { grids: grid.grids }, params: { placement: per_horizon }").replace(
                "assemble: { type: assemblers.columns,  in: { grids: map.grids } }",
                "orthogonalize: { type: optimizers.orthogonality, in: { grids: map.grids } }\n"
                "  assemble: { type: assemblers.columns,  in: { grids: orthogonalize.grids } }").replace(
                "write:    { type: writers.vtu,         in: { mesh: fill.mesh }",
                "quality:  { type: analyzers.quality,   in: { mesh: fill.mesh, grids: orthogonalize.grids } }\n"
                "  report:   { type: writers.quality,     in: { report: quality.report }, params: { path: REPORT } }\n"
                "  write:    { type: writers.vtu,         in: { mesh: quality.mesh }")
            runs = {}
            for name, args in (("without", ["--skip", "orthogonalize"]), ("traded", ["--set", "orthogonalize.guard=false"]),
                               ("guarded", [])):
                out, report = self.tmp / f"{name}.vtu", self.tmp / f"{name}.json"
                r = self.run_text(text.replace("OUT", str(out)).replace("REPORT", str(report)), *args)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.check(out, volumes[case], 1e-3)  # the fold's chord error: bilinear faces, curved horizons
                quality = json.loads(report.read_text())
                self.assertEqual(quality["scalars"]["inverted_cells"], 0)
                runs[name] = {m["name"]: m for m in quality["metrics"]}
            plain, traded, guarded = runs["without"], runs["traded"], runs["guarded"]
            self.assertLess(traded["orthogonality"]["p5"], plain["orthogonality"]["p5"], faults)
            FaultBands.all_better(self, plain, guarded)

    def test_bands_orthogonality_optimizer_with_shared_placement(self):
        """With placement shared the assembler cuts the cells beside a fault path in ways the
        objective does not see: fault_neighbours auto keeps those nodes fixed there (1990 fewer
        free nodes on modelA4 at 100 x 100). Freed, they once inverted a pyramid there; whichever
        way, a mesh is written valid, or refused with nothing written."""
        model = self.ringmesh("modelA4")
        text = (SOURCE / "workflows" / "cgm-per-horizon.yaml").read_text()
        free = {}
        for neighbours in ("auto", "free"):
            out = self.tmp / f"{neighbours}.vtu"
            r = self.run_text(text, "--set", f"read.path={model}", "--set", f"write.path={out}", "--set",
                              "match.placement=shared", "--set", f"orthogonalize.fault_neighbours={neighbours}")
            free[neighbours] = int(re.search(r"orthogonalize: (\d+) free nodes", r.stderr).group(1))
            if neighbours == "auto" or r.returncode == 0:
                self.assertEqual(r.returncode, 0, r.stderr)
                self.check(out, BOX_VOLUME, 1e-3)
            else:
                self.assertEqual(r.returncode, 1, r.stderr)
                self.assertIn("would be inverted", r.stderr)
                self.assertFalse(out.exists())
        self.assertEqual(free["free"] - free["auto"], 1990)

    def test_bands_fill_layer_by_layer_where_tetgen_fails(self):
        """A part TetGen fails on is filled again layer by layer: the layers share their horizon and
        fault facets, which -Y keeps, so the mesh is as conforming, exact and labelled as in one go."""
        faults = [(5000, 3000, 0, 60, 120)]
        out = self.tmp / "mesh.vtu"
        r = self.run_in_bands(out, faults, "--set", f"fill.tetgen={SOURCE / 'tests/mesher/failing_tetgen.sh'}")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("1 parts TetGen failed on filled again layer by layer", r.stderr)
        report = self.check(out, synthetic_volume(faults, (250, 300, 200, 350)), 1e-9)
        self.assertGreater(report["cells_by_type"]["tetra"], 0)
        self.layers_and_sides(out, faults, (250, 300, 200, 350))

    def test_bands_fail_clearly_when_a_layer_fails_too(self):
        out = self.tmp / "mesh.vtu"
        r = self.run_in_bands(out, [(5000, 3000, 0, 60, 120)], "--set",
                              f"fill.tetgen={SOURCE / 'tests/mesher/failing_tetgen.sh'}",
                              env=dict(os.environ, BASINMESH_TEST_TETGEN_FAILS="always"))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("tetgen failed on the fault bands: tetgen: tetgen.cxx:19394: int "
                      "tetgenmesh::addsteiner4recoversegment(tetgenmesh::face*, int): Assertion `0' failed.", r.stderr)
        self.assertFalse(out.exists())

    def test_bands_mesh_lips_that_cross(self):
        """modelA4's F1 ends inside the model and its throw grows past a layer's thickness along it:
        the lip of H2b on one side crosses that of H1b on the other (and F2's lips cross twice). The
        fault is rebuilt with a point where the lips cross, F1's tip line closed along its length,
        and the cells the fault passes through found in 3D: valid, conforming, the box's volume, at
        50, 100 and 200 cells a side (TetGen failed on the bands before, and earlier still they were
        refused; at 200 a pyramid on a horizon face stood on the wrong side of it until its apex
        followed the face's normal)."""
        for cells in (50, 100, 200):
            out = self.tmp / f"a4-{cells}.vtu"
            r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA4")), str(out), "--set",
                                "match.placement=per_horizon", "--set", f"grid.cells=[{cells},{cells}]"],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("3 points where a fault's lips cross, both horizons meeting there", r.stderr)
            stats = self.check(out, BOX_VOLUME, 1e-3)
            self.assertGreater(stats["cells_by_type"]["tetra"], 0)
            self.assertGreaterEqual(stats["hex_fraction_by_volume"], 0.75)

    def test_bands_mesh_faults_that_meet(self):
        """modelA5's f3 runs from the box's north side to f1, ends on it, and stops above box_bottom.
        f3 is rebuilt first; its ends from the top down are the junction line on f1, where f1's lips
        on the cut side jump by f3's throw (both copies of the junction node) and the other side's
        lips cross it (a point on both); f1 is zipped on each side of that line, and below f3's
        last lip the layer is one on both sides. Valid, conforming (no T-junction along the line),
        the box's volume, both faults' faces tagged, at 50, 90 and 100 cells a side. At 100 (the
        default) plain `basinmesh mesh` gets there: placement auto finds that the shared chains fold.
        At 90 no node of f1's chain can take the junction on h2: the matcher inserts a column and a
        row through its cell on every horizon, and one can."""
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
        per_horizon = ["--set", "match.placement=per_horizon"]
        for cells, args, refined in ((50, [*per_horizon, "--set", "grid.cells=[50,50]"], "0 grid lines inserted"),
                                     (90, [*per_horizon, "--set", "grid.cells=[90,90]"],
                                      "2 grid lines inserted (refined): 92 x 92 nodes"),
                                     (100, [], "0 grid lines inserted")):
            out = self.tmp / f"a5-{cells}.vtu"
            r = subprocess.run([BIN, "mesh", str(self.ringmesh("modelA5")), str(out), *args], capture_output=True,
                               text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual("placement auto: horizon box_top: following the shared fault chains folds quad" in r.stderr,
                             not args)
            self.assertIn(refined, r.stderr)
            stats = self.check(out, BOX_VOLUME, 1e-3)
            self.assertGreater(stats["cells_by_type"]["tetra"], 0)
            self.assertGreaterEqual(stats["hex_fraction_by_volume"], 0.8)
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(str(out.with_name(out.stem + "_faces.vtp")))
            reader.Update()
            faces = reader.GetOutput()
            names = faces.GetFieldData().GetAbstractArray("face_tag_names")
            tags = list(vtk_to_numpy(faces.GetCellData().GetArray("face_tag")))
            for fault in ("f1", "f3"):
                tag = [names.GetValue(k) for k in range(names.GetNumberOfValues())].index(fault)
                self.assertGreater(tags.count(tag), 100, (cells, fault))


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
