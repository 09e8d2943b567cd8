"""Isolated faults end to end: sources.synthetic with a vertical fault whose trace ends inside the model at
both ends (each horizon it cuts is one surface with a slit, its two lips meeting at the tips), meshed by the
constrained-grid chain with both placements, every mesh judged by the independent checker (mesh_checker.py:
validity, conformity, the exact volume).

The volume is exact whatever the throw: the fault is vertical and moves z only, so the top and bottom
horizons are flat where the fault leaves them uncut, and where it cuts every horizon alike (no length step,
no other fault) the bottom is the top moved down by the total thickness. Hence fold_amplitude 0, and the
first and last horizons uncut whenever the horizons differ in plan."""
import math
import os
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from chain import cgm_workflow, read_synthetic  # noqa: E402
import mesh_checker  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from testing import TempDirTestCase  # noqa: E402

BIN = os.environ["BASINMESH_BIN"]
THICKNESSES = (250, 300, 200, 350)  # five horizons
BOX = (10000.0, 6000.0)  # sources.synthetic's default extent


def fault(x, y, strike, dip, throw, length=0.0, length_step=0.0, first=0, last=0):
    """One fault's entries in the parallel fault lists; length 0 crosses the box."""
    return {"x": x, "y": y, "strike": strike, "dip": dip, "throw": throw, "length": length,
            "length_step": length_step, "first_horizon": first, "last_horizon": last}


def workflow(out, faults, placement, cells=(50, 30), resolution=100, thicknesses=THICKNESSES):
    """sources.synthetic (flat, four layers) meshed by the constrained-grid chain."""
    lists = ", ".join(f"fault_{key}: {[f[key] for f in faults]}" for key in
                      ("x", "y", "strike", "dip", "throw", "length", "length_step", "first_horizon", "last_horizon"))
    params = f"thicknesses: {list(thicknesses)}, fold_amplitude: 0, resolution: {resolution}, {lists}"
    return cgm_workflow(read_synthetic(params), out, cells, placement, name="isolated-fault-test")


def volume(faults, thicknesses=THICKNESSES):
    """Box area x total thickness, less each dipping north-south fault's heave strip (an isolated fault is
    vertical: it takes no area)."""
    area = BOX[0] * BOX[1]
    for f in faults:
        if f["length"] == 0 and f["dip"] < 90:
            assert f["strike"] % 180 == 0, "the formula is for north-south faults"
            area -= BOX[1] * f["throw"] / math.tan(math.radians(f["dip"]))
    return area * sum(thicknesses)


class IsolatedFault(TempDirTestCase):
    tmp_prefix = "isolated"

    def mesh(self, faults, **kw):
        """Meshes the basin with each placement: valid, conforming, the exact volume, and faces on the
        isolated fault (the first in the list) tagged with it."""
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy

        for placement in ("auto", "per_horizon"):
            with self.subTest(placement=placement):
                out = self.tmp / placement / "mesh.vtu"
                out.parent.mkdir()
                wf = self.tmp / placement / "wf.yaml"
                wf.write_text(workflow(out, faults, placement, **kw))
                r = subprocess.run([BIN, "run", str(wf)], capture_output=True, text=True, timeout=600)
                self.assertEqual(r.returncode, 0, r.stderr)
                report = mesh_checker.check(str(out), expect_volume=volume(faults, kw.get("thicknesses", THICKNESSES)),
                                            volume_rtol=1e-9)
                self.assertTrue(report["ok"], report["violations"])
                reader = vtk.vtkXMLPolyDataReader()
                reader.SetFileName(str(out.with_name(out.stem + "_faces.vtp")))
                reader.Update()
                faces = reader.GetOutput()
                names = faces.GetFieldData().GetAbstractArray("face_tag_names")
                names = [names.GetValue(k) for k in range(names.GetNumberOfValues())]
                self.assertIn("F1", names)
                tags = list(vtk_to_numpy(faces.GetCellData().GetArray("face_tag")))
                self.assertGreater(tags.count(names.index("F1")), 0, "no face on the isolated fault")

    def test_isolated_fault_across_every_horizon(self):
        # Every horizon cut alike: the bottom is the top moved down, whatever the throw.
        self.mesh([fault(5000, 3000, 0, 90, 120, length=3000)])

    def test_isolated_fault_on_some_horizons_only(self):
        # It dies out between H1 and H2 and between H3 and H4.
        self.mesh([fault(5000, 3000, 30, 90, 120, length=2500, first=2, last=3)])

    def test_isolated_fault_whose_tips_move_between_horizons(self):
        # The trace 300 m longer per horizon going down, 150 m at each tip: 2300 m on H2, 2900 m on H4.
        self.mesh([fault(5000, 3000, 0, 90, 120, length=2000, length_step=300, first=2, last=4)])

    def test_isolated_fault_beside_a_dipping_fault_across_the_box(self):
        # In the hanging wall of a dipping fault (strike 0, dip 60) that crosses the box.
        self.mesh([fault(6000, 3000, 0, 90, 100, length=2000, first=2, last=4), fault(2500, 3000, 0, 60, 120)])

    def test_isolated_fault_whose_wall_stops_short_of_a_tip(self):
        # A node on the trace beside the west tip has one copy: it took whichever side of the slit the point
        # location returned, the hanging wall on the top and the foot wall on the bottom (1.4 m apart, the
        # volume 1.5e-6 off); it takes the mean of both sides now, on every horizon alike.
        self.mesh([fault(6310, 790, 274, 90, 70, length=2500)], cells=(57, 36), thicknesses=(160, 280))

    def test_isolated_fault_with_a_short_slit(self):
        # 240 m long: 1.2 cells of the 200 m grid (the source's horizons at 50 m, so that it may be that short).
        self.mesh([fault(5000, 3000, 0, 90, 40, length=240, first=2, last=4)], resolution=50)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
