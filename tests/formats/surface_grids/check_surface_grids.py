"""`basinmesh convert` on the Reek horizon grids, checked by VTK's Python reader against counts made
here with struct.unpack and numpy; and broken files: a non-zero exit, the reader's message, no output."""
import os
import shutil
import struct
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "support"))
from testing import TempDirTestCase  # noqa: E402

BIN = os.environ["BASINMESH_BIN"]
SOURCE = Path(os.environ["BASINMESH_SOURCE_DIR"])
XTGEO = Path(os.environ.get("BASINMESH_SHARED_DIR", "")) / "data" / "xtgeo"
CORPUS = SOURCE / "tests" / "corpus"
GRI = ["01_topreek_rota.gri", "02_midreek_rota.gri", "03_lowreek_rota.gri", "04_basereek_rota.gri"]

try:
    import numpy as np
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:  # Debian's python3-vtk9 and python3-numpy
    print(f"needs VTK's and numpy's Python bindings: {e}")
    sys.exit(77)


def scan_gri(path):
    """NX, NY and the stored values of an IRAP binary grid, walking its Fortran records."""
    data = path.read_bytes()
    at, records = 0, []
    while at < len(data):
        (length,) = struct.unpack(">i", data[at:at + 4])
        records.append(data[at + 4:at + 4 + length])
        (end,) = struct.unpack(">i", data[at + 4 + length:at + 8 + length])
        assert end == length
        at += length + 8
    ny = struct.unpack(">i", records[0][4:8])[0]
    nx = struct.unpack(">i", records[1][0:4])[0]
    values = np.concatenate([np.frombuffer(r, dtype=">f4") for r in records[3:]]).astype(np.float64)
    return nx, ny, values.reshape(ny, nx)


def scan_fgr(path):
    tokens = path.read_text().split()
    ny, nx = int(tokens[1]), int(tokens[8])
    return nx, ny, np.array(tokens[19:], dtype=np.float64).reshape(ny, nx)


def triangles(defined):
    """2 per cell with four defined corners, 1 per cell with three."""
    corners = (defined[:-1, :-1].astype(int) + defined[:-1, 1:] + defined[1:, :-1] + defined[1:, 1:])
    return int(2 * np.count_nonzero(corners == 4) + np.count_nonzero(corners == 3))


def run(*args, cwd):
    return subprocess.run([BIN, *args], capture_output=True, text=True, cwd=cwd, timeout=300)


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


class Convert(TempDirTestCase):
    tmp_prefix = "grids"

    def check_grid(self, source, nx, ny, values, undefined):
        self.assertEqual((nx, ny), (554, 451))
        defined = ~undefined(values)
        out = self.tmp / (source.stem + ".vtp")
        r = run("convert", str(source), str(out), cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"{nx} x {ny} nodes ({np.count_nonzero(defined)} defined)", r.stderr)
        poly = read_vtp(out)
        self.assertEqual(poly.GetNumberOfPoints(), np.count_nonzero(defined))
        self.assertEqual(poly.GetNumberOfPolys(), triangles(defined))
        # z up: the file's depths, negated, in node order (i fastest).
        points = vtk_to_numpy(poly.GetPoints().GetData())
        np.testing.assert_allclose(points[:, 2], -values[defined], rtol=0, atol=1e-9)
        # Every triangle counterclockwise seen from above.
        cells = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        a, b, c = points[cells[:, 0]], points[cells[:, 1]], points[cells[:, 2]]
        area = 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1]))
        self.assertTrue(np.all(area > 0), area.min())
        names = poly.GetFieldData().GetAbstractArray("surface_names")
        self.assertEqual(names.GetValue(0), source.stem)
        return points

    def test_four_binary_grids(self):
        if not XTGEO.is_dir():
            raise unittest.SkipTest("needs ../shared/data")
        for name in GRI:
            with self.subTest(name):
                nx, ny, values = scan_gri(XTGEO / name)
                self.check_grid(XTGEO / name, nx, ny, values, lambda v: (v >= 0.99e30) | (v == 9999900.0))

    def test_ascii_twin_gives_the_same_points(self):
        if not XTGEO.is_dir():
            raise unittest.SkipTest("needs ../shared/data")
        nx, ny, values = scan_fgr(XTGEO / "topreek_rota.fgr")
        ascii_points = self.check_grid(XTGEO / "topreek_rota.fgr", nx, ny, values, lambda v: v == 9999900.0)
        nx, ny, values = scan_gri(XTGEO / GRI[0])
        binary_points = self.check_grid(XTGEO / GRI[0], nx, ny, values, lambda v: v >= 0.99e30)
        np.testing.assert_allclose(ascii_points[:, :2], binary_points[:, :2], rtol=0, atol=1e-3)
        np.testing.assert_allclose(ascii_points[:, 2], binary_points[:, 2], rtol=0, atol=5.1e-5)

    def test_broken_files_fail_and_leave_nothing(self):
        # (case, an output whose writer takes what the case's reader gives, so the reader runs)
        cases = [(CORPUS / "irap" / "marker_mismatch.gri", "out.vtp"),
                 (CORPUS / "irap" / "letter_in_value.fgr", "out.vtp"),
                 (CORPUS / "zmap" / "letter_in_value.zmap", "out.vtp"),
                 (CORPUS / "polygons" / "letter.zmap", "out.xyz"),
                 (CORPUS / "polygons" / "letter.csv", "out.xyz"),
                 (CORPUS / "polygons" / "letter.xyz", "out.pol")]
        for case, reached in cases:
            expected = (case.parent / (case.name + ".expected")).read_text().strip().split(":", 1)[1]
            # Under its own name, so that the message names it as the corpus does.
            local = self.tmp / case.name
            shutil.copyfile(case, local)
            for out in ["out.vtu", reached]:
                with self.subTest(case=case.name, out=out):
                    r = run("convert", case.name, out, cwd=self.tmp)
                    self.assertNotEqual(r.returncode, 0, r.stderr)
                    self.assertEqual([p.name for p in self.tmp.iterdir()], [case.name])
                    if out == reached:  # .vtu takes neither a model nor polylines: refused before reading
                        self.assertIn(expected, r.stderr)
            local.unlink()


if __name__ == "__main__":
    outcome = unittest.main(verbosity=2, exit=False).result
    if not outcome.wasSuccessful():
        sys.exit(1)
    if not XTGEO.is_dir():
        print("needs ../shared/data: absent (the real-file checks were skipped)")
        sys.exit(77)
