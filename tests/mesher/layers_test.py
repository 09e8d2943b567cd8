"""Cells per stratigraphic layer (layerers.stratigraphic, built by assemblers.columns), end to end, judged by
the independent checker (mesh_checker.py: validity, conformity, volume) and by reading the cell arrays back
with VTK: each layer's cells count and volume, the k array's numbering, and the cells' thicknesses for each
style. Faulted basins too: across a fault each side's sub-layer points cut the other side's faces, so the
mesh must stay conforming there."""
import math
import os
import subprocess
import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fault_network_model as network  # noqa: E402
from chain import cgm_workflow, read_gocad, read_synthetic  # noqa: E402
import mesh_checker  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from testing import TempDirTestCase  # noqa: E402

BIN = os.environ["BASINMESH_BIN"]
SOURCE = Path(__file__).resolve().parents[2]
RINGMESH = Path(os.environ.get("BASINMESH_SHARED_DIR", SOURCE.parent / "shared")) / "data" / "ringmesh"
RINGMESH_VOLUME = 776228600459.1  # the box every ringmesh benchmark model fills
THICKNESSES = (250, 300, 200)
BOX = (10000.0, 6000.0)  # sources.synthetic's default extent
FLAT = f"thicknesses: {list(THICKNESSES)}, fold_amplitude: 0"
UNFAULTED = FLAT + ", fault_x: [], fault_y: [], fault_strike: [], fault_dip: [], fault_throw: []"

def heave_volume(dip, throw):
    """The box's volume less a north-south fault's heave strip."""
    return (BOX[0] - throw / math.tan(math.radians(dip))) * BOX[1] * sum(THICKNESSES)


class Layering(TempDirTestCase):
    tmp_prefix = "layers"

    def run_chain(self, read, layering, name, cells=(40, 24), placement="auto"):
        out = self.tmp / name / "mesh.vtu"
        out.parent.mkdir()
        wf = out.parent / "wf.yaml"
        wf.write_text(cgm_workflow(read, out, cells, placement, layering=layering, name="layers-test"))
        return subprocess.run([BIN, "run", str(wf)], capture_output=True, text=True, timeout=600), out

    def mesh(self, read, layering, name, volume, **kw):
        """Runs the chain: a valid, conforming mesh of that volume (1e-9); returns the checker's mesh."""
        r, out = self.run_chain(read, layering, name, **kw)
        self.assertEqual(r.returncode, 0, r.stderr)
        report = mesh_checker.check(str(out), expect_volume=volume, volume_rtol=1e-9)
        self.assertTrue(report["ok"], report["violations"])
        return mesh_checker.read_vtu(str(out)), r.stderr

    @staticmethod
    def volumes_by(mesh, array):
        """The mesh's volume summed by the values of a cell array."""
        v = np.zeros(len(mesh.types))
        for t in np.unique(mesh.types):
            cells = np.flatnonzero(mesh.types == t)
            ids = np.stack([mesh.connectivity[mesh.offsets[c]:mesh.offsets[c + 1]] for c in cells])
            v[cells] = mesh_checker.cell_volumes(mesh.points[ids], int(t))
        keys = mesh.cell_data[array]
        return {int(k): float(v[keys == k].sum()) for k in np.unique(keys)}

    @staticmethod
    def z_extent(mesh, k):
        """Each cell of sub-layer k: the z extent of its corners (max - min)."""
        out = []
        for a, b, t, kk in zip(mesh.offsets[:-1], mesh.offsets[1:], mesh.types, mesh.cell_data["k"]):
            if kk == k:
                z = mesh.points[mesh.connectivity[a:b], 2]
                out.append(z.max() - z.min())
        return np.array(out)

    def test_unfaulted_counts_k_and_equal_parts(self):
        base, _ = self.mesh(read_synthetic(UNFAULTED), "cells: [1]", "one", BOX[0] * BOX[1] * sum(THICKNESSES))
        self.assertEqual(len(base.types), 40 * 24 * 3)
        mesh, log = self.mesh(read_synthetic(UNFAULTED), "cells: [4]", "four", BOX[0] * BOX[1] * sum(THICKNESSES))
        self.assertIn("cells per layer: 4 4 4 (12 layers of cells)", log)
        self.assertEqual(len(mesh.types), 40 * 24 * 12)
        self.assertTrue((mesh.types == 12).all(), "every cell a hexahedron")
        k, layer = mesh.cell_data["k"], mesh.cell_data["layer"]
        self.assertEqual(sorted(np.unique(k).tolist()), list(range(12)))
        np.testing.assert_array_equal(layer, k // 4)
        for kk in range(12):
            np.testing.assert_allclose(self.z_extent(mesh, kk), THICKNESSES[kk // 4] / 4, rtol=1e-9)

    def test_one_count_per_layer(self):
        mesh, log = self.mesh(read_synthetic(UNFAULTED), "cells: [1, 3, 5]", "list", BOX[0] * BOX[1] * sum(THICKNESSES))
        self.assertIn("cells per layer: 1 3 5 (9 layers of cells)", log)
        k, layer = mesh.cell_data["k"], mesh.cell_data["layer"]
        np.testing.assert_array_equal(np.bincount(k.astype(int)), [40 * 24] * 9)
        np.testing.assert_array_equal(np.bincount(layer.astype(int)), [40 * 24 * n for n in (1, 3, 5)])

    def test_follow_top_and_base_keep_the_step_and_the_last_cell_takes_the_rest(self):
        volume = BOX[0] * BOX[1] * sum(THICKNESSES)
        top, _ = self.mesh(read_synthetic(UNFAULTED), "cells: [4], style: follow_top, thickness: 40", "top", volume)
        base, _ = self.mesh(read_synthetic(UNFAULTED), "cells: [4], style: follow_base, thickness: 40", "base", volume)
        for layer, h in enumerate(THICKNESSES):
            for s in range(4):
                k = 4 * layer + s
                np.testing.assert_allclose(self.z_extent(top, k), 40 if s < 3 else h - 120, rtol=1e-9)
                np.testing.assert_allclose(self.z_extent(base, k), 40 if s > 0 else h - 120, rtol=1e-9)

    def test_follow_top_where_the_layer_is_thinner_than_its_cells_divides_it_evenly(self):
        # 200 m layer, 5 cells of 50 m asked: it holds 4 of them, so 5 of 40 m; the 300 m one 4 x 50 + 100.
        mesh, _ = self.mesh(read_synthetic(UNFAULTED), "cells: [5], style: follow_top, thickness: 50", "thin",
                            BOX[0] * BOX[1] * sum(THICKNESSES))
        for s in range(5):
            np.testing.assert_allclose(self.z_extent(mesh, 10 + s), 40, rtol=1e-9)
            np.testing.assert_allclose(self.z_extent(mesh, 5 + s), 50 if s < 4 else 100, rtol=1e-9)

    def test_thickness_style_counts_from_the_mean_thickness(self):
        _, log = self.mesh(read_synthetic(UNFAULTED), "style: thickness, thickness: 60", "target",
                           BOX[0] * BOX[1] * sum(THICKNESSES))
        self.assertIn("cells per layer: 4 5 3 (12 layers of cells)", log)  # 250/60, 300/60, 200/60 rounded

    def test_dipping_faults_stay_conforming_with_each_layers_volume(self):
        # Two faults dipping 60 and 70: the sub-layers of each side cut the other side's faces.
        faults = "fault_x: [3000, 7000], fault_y: [3000, 3000], fault_strike: [0, 180], fault_dip: [60, 70], " \
                 "fault_throw: [80, 60]"
        volume = heave_volume(60, 80) + heave_volume(70, 60) - BOX[0] * BOX[1] * sum(THICKNESSES)
        one, _ = self.mesh(read_synthetic(f"{FLAT}, {faults}"), "cells: [1]", "one", volume)
        three, _ = self.mesh(read_synthetic(f"{FLAT}, {faults}"), "cells: [3]", "three", volume)
        self.assertEqual(sorted(np.unique(three.cell_data["k"]).tolist()), list(range(9)))
        by_layer_one, by_layer_three = self.volumes_by(one, "layer"), self.volumes_by(three, "layer")
        for layer in range(3):
            self.assertAlmostEqual(by_layer_three[layer] / by_layer_one[layer], 1.0, delta=1e-9)
        np.testing.assert_array_equal(three.cell_data["layer"], three.cell_data["k"] // 3)

    def test_a_fault_network_stays_conforming(self):
        model = self.tmp / "network.ts"
        text, _ = network.network_model({"F1": [(20, 0), (20, 30)], "F2": [(20, 12), (50, 12)],
                                         "F3": [(0, 18), (20, 18)]})
        model.write_text(text)
        read = read_gocad(model)
        volume = network.NX * network.STEP * network.NY * network.STEP * (network.TOP - network.BASE)
        mesh, _ = self.mesh(read, "cells: [2, 3, 2]", "network", volume, cells=(50, 30))
        self.assertEqual(int(mesh.cell_data["k"].max()), 6)

    def test_an_isolated_fault_stays_conforming(self):
        faults = "fault_x: [5000], fault_y: [3000], fault_strike: [20], fault_dip: [90], fault_throw: [60], " \
                 "fault_length: [3000], fault_first_horizon: [2], fault_last_horizon: [3]"
        self.mesh(read_synthetic(f"{FLAT}, {faults}"), "cells: [3]", "isolated", BOX[0] * BOX[1] * sum(THICKNESSES))

    def test_dipping_fault_with_fault_bands(self):
        # per_horizon: the columns stay vertical and the fault crosses them in a band per layer, filled by
        # TetGen; the faces the band shares with the divided column cells are divided alike.
        faults = "fault_x: [5000], fault_y: [3000], fault_strike: [0], fault_dip: [60], fault_throw: [80]"
        mesh, _ = self.mesh(read_synthetic(f"{FLAT}, {faults}"), "cells: [3]", "bands", heave_volume(60, 80),
                            placement="per_horizon")
        self.assertGreater(int((mesh.types == 10).sum()), 0, "no fault band filled")
        self.assertEqual(sorted(np.unique(mesh.cell_data["k"]).tolist()), list(range(9)))

    def test_refusals(self):
        r, out = self.run_chain(read_synthetic(UNFAULTED), "cells: [2, 3]", "wrong-count")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("cells lists 2 counts for 3 layers: give one count for every layer, or one per layer",
                      r.stderr)
        self.assertFalse(out.exists())
        r, out = self.run_chain(read_synthetic(UNFAULTED), "style: thickness", "no-thickness")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("style thickness needs a target cell thickness above 0", r.stderr)
        self.assertFalse(out.exists())



class TenCellsPerLayerOnModels(TempDirTestCase):
    tmp_prefix = "layers"

    def test_ringmesh_models_with_ten_cells_per_layer(self):
        # `basinmesh mesh MODEL OUT --set layer.cells=10`: shared placement on modelA2 and modelA4 (where the
        # sub-layers of the two sides cross between grid nodes and are welded), fault bands on modelA5.
        # Floors a little under what they give today (hex % by count and by volume).
        for model, hex_count, hex_volume in (("modelA2", 0.87, 0.97), ("modelA4", 0.86, 0.97), ("modelA5", 0.70, 0.85)):
            with self.subTest(model=model):
                path = RINGMESH / f"{model}.ml"
                if not path.exists():
                    self.skipTest(f"{path} is absent (../shared not beside the checkout)")
                out = self.tmp / f"{model}.vtu"
                r = subprocess.run([BIN, "mesh", str(path), str(out), "--set", "layer.cells=10"], capture_output=True,
                                   text=True, timeout=600)
                self.assertEqual(r.returncode, 0, r.stderr)
                report = mesh_checker.check(str(out), expect_volume=RINGMESH_VOLUME, volume_rtol=1e-6)
                self.assertTrue(report["ok"], report["violations"])
                stats = report["statistics"]
                self.assertGreaterEqual(stats["hex_fraction_by_count"], hex_count)
                self.assertGreaterEqual(stats["hex_fraction_by_volume"], hex_volume)
                mesh = mesh_checker.read_vtu(str(out))
                self.assertEqual(sorted(np.unique(mesh.cell_data["k"]).tolist()), list(range(40)))
                self.assertGreaterEqual(len(mesh.types), 4 * 10 * 100 * 100 * 0.9)

if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
