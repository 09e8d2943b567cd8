"""Shared by the Python tests and checks: a unittest case with a fresh temporary folder per test, and the
sample-writer run and failure report of the check_*.py scripts."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path


class TempDirTestCase(unittest.TestCase):
    """self.tmp: a fresh folder <temp>/basinmesh-<tmp_prefix>-XXXXXXXX for each test, removed afterwards."""

    tmp_prefix = "test"

    def setUp(self):
        super().setUp()
        self.tmp = Path(tempfile.mkdtemp(prefix=f"basinmesh-{self.tmp_prefix}-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)
        super().tearDown()


def sample_program(variable):
    """The sample writer named by environment variable `variable`; exits 1 (a failure) when it is unset."""
    sample = os.environ.get(variable)
    if not sample:
        print(f"{variable} is not set")
        sys.exit(1)
    return sample


def write_samples(sample, folder):
    """Runs the sample writer on `folder`; returns the JSON it printed (what it wrote there)."""
    r = subprocess.run([sample, folder], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def check_convert_refused(check, binary, case, source, out, expected_file):
    """`basinmesh convert source out` must fail, print the message of `expected_file` (past its first ':', the
    file name) on stderr, and leave no `out`; each miss goes to check(False, message)."""
    r = subprocess.run([binary, "convert", source, out], capture_output=True, text=True, timeout=60)
    with open(expected_file) as f:
        expected = f.read().strip()
    check(r.returncode != 0, f"convert {case}: exit 0")
    check(expected.split(":", 1)[1] in r.stderr, f"convert {case}: stderr {r.stderr!r}, expected {expected!r}")
    check(not os.path.exists(out), f"convert {case}: left {out}")


def report(failures):
    """Prints each failure; the exit status: 1 with failures, else 0."""
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


def read_vtp_triangles(path):
    """The points and triangles of a VTK XML PolyData file, read with VTK's reader (AssertionError if a polygon
    is not a triangle)."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    data = reader.GetOutput()
    polys = data.GetPolys()
    assert np.all(np.diff(vtk_to_numpy(polys.GetOffsetsArray())) == 3), f"{path}: a polygon is not a triangle"
    return vtk_to_numpy(data.GetPoints().GetData()), vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)
