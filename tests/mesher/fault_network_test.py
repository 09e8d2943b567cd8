"""Networks of faults (fault_network_model.py builds them): faults ending on faults at one or both ends
(T and H junctions, or a tip at the other end), several ending on one from either side, a chain of faults
each ending on the next,
faults that cross (X), all meshed valid and conforming with the box's volume exactly, shared (auto) and
per horizon."""
import itertools
import os
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fault_network_model as network  # noqa: E402
from chain import cgm_workflow, read_gocad  # noqa: E402
import mesh_checker  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from testing import TempDirTestCase  # noqa: E402

BIN = os.environ["BASINMESH_BIN"]
VOLUME = network.NX * network.STEP * network.NY * network.STEP * (network.TOP - network.BASE)

NETWORKS = {
    "T": {"F1": [(25, 0), (25, 30)], "F2": [(0, 15), (25, 15)]},
    "H": {"F1": [(15, 0), (15, 30)], "F2": [(35, 0), (35, 30)], "F3": [(15, 15), (35, 15)]},
    "two ending on one from both sides": {"F1": [(25, 0), (25, 30)], "F2": [(0, 10), (25, 10)],
                                          "F3": [(25, 20), (50, 20)]},
    "two ending on one from one side": {"F1": [(25, 0), (25, 30)], "F2": [(0, 10), (25, 10)],
                                        "F3": [(0, 20), (25, 20)]},
    "a chain": {"F1": [(25, 0), (25, 30)], "F2": [(0, 15), (25, 15)], "F3": [(10, 0), (10, 15)]},
    "a fault ending on another and inside the horizon": {"F1": [(25, 0), (25, 30)], "F2": [(10, 15), (25, 15)]},
    "X": {"F1": [(25, 0), (25, 30)], "F2": [(0, 15), (50, 15)]},
    "X with a fault ending on each half": {"F1": [(25, 0), (25, 30)], "F2": [(0, 15), (50, 15)],
                                           "F3": [(10, 0), (10, 15)], "F4": [(40, 15), (40, 30)]},
}


class FaultNetworks(TempDirTestCase):
    tmp_prefix = "network"

    def mesh(self, faults, placement="auto", cells=(50, 30)):
        model, out = self.tmp / "model.ts", self.tmp / "mesh.vtu"
        text, blocks = network.network_model(faults)
        model.write_text(text)
        wf = self.tmp / "wf.yaml"
        wf.write_text(cgm_workflow(read_gocad(model), out, cells, placement, name="fault-network"))
        return subprocess.run([BIN, "run", str(wf)], capture_output=True, text=True, timeout=600), out, blocks

    def test_networks_mesh_valid_with_the_box_volume(self):
        # The faults on grid lines (50 x 30) and between them (43 x 27).
        for name, faults in NETWORKS.items():
            for placement, cells in itertools.product(("auto", "per_horizon"), ((50, 30), (43, 27))):
                with self.subTest(network=name, placement=placement, cells=cells):
                    r, out, blocks = self.mesh(faults, placement, cells)
                    self.assertEqual(r.returncode, 0, r.stderr)
                    report = mesh_checker.check(str(out), expect_volume=VOLUME, volume_rtol=1e-9)
                    self.assertTrue(report["ok"], report["violations"])
                    # The throws are in the mesh: cells cut to meet the other side of every fault.
                    self.assertGreaterEqual(blocks, len(faults))
                    self.assertRegex(r.stderr, r"[1-9]\d* column cells cut to meet the other side of a fault")


if __name__ == "__main__":
    unittest.main()
