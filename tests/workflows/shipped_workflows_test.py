"""Every workflow in workflows/ runs from a copy of the repository with nothing beside it, from another
working folder, and every mesh it writes passes the independent checker; the sample model the workflows
read is what its recipe writes, byte for byte."""
import os
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

SOURCE = Path(os.environ["BASINMESH_SOURCE_DIR"])
BIN = os.environ["BASINMESH_BIN"]
sys.path.insert(0, str(SOURCE / "tests" / "mesher"))
sys.path.insert(0, str(SOURCE / "tests" / "triangulators"))
import mesh_checker  # noqa: E402
import planar_checker  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "support"))
from testing import TempDirTestCase  # noqa: E402


class ShippedWorkflows(TempDirTestCase):
    tmp_prefix = "shipped"

    def setUp(self):
        super().setUp()
        # What a clone holds that the workflows may read; no ../shared beside it.
        self.repo = self.tmp / "clone"
        for part in ("workflows", "share"):
            shutil.copytree(SOURCE / part, self.repo / part)
        self.work = self.tmp / "elsewhere"
        self.work.mkdir()

    def test_every_shipped_workflow_runs_from_a_clone(self):
        workflows = sorted((self.repo / "workflows").glob("*.yaml"))
        self.assertGreaterEqual(len(workflows), 7)
        for wf in workflows:
            with self.subTest(workflow=wf.name):
                out = self.work / wf.stem
                out.mkdir()
                r = subprocess.run([BIN, "run", str(wf), "-q"], cwd=out, capture_output=True, text=True, timeout=600)
                self.assertEqual(r.returncode, 0, r.stderr)
                meshes = sorted(p for p in out.rglob("*.vtu"))
                self.assertTrue(meshes, f"{wf.name} wrote no mesh in the working folder")
                for mesh in meshes:
                    checker = planar_checker if planar_checker.is_planar(str(mesh)) else mesh_checker
                    report = checker.check(str(mesh))
                    self.assertTrue(report["ok"], (mesh.name, report["violations"]))
                    self.assertGreater(report["cells"], 1000, mesh.name)
        # Nothing was written beside the workflows.
        self.assertEqual(sorted(p.name for p in (self.repo / "workflows").iterdir()), [w.name for w in workflows])

    def test_the_sample_model_is_what_its_recipe_writes(self):
        recipe = self.repo / "share" / "models" / "sample-basin.yaml"
        shipped = (self.repo / "share" / "models" / "sample-basin.ts").read_bytes()
        again = self.work / "again.ts"
        r = subprocess.run([BIN, "run", str(recipe), "-q", "--set", f"write.path={again}"], capture_output=True,
                           text=True, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(again.read_bytes(), shipped)


if __name__ == "__main__":
    unittest.main()
