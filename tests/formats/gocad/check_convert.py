#!/usr/bin/env python3
"""`basinmesh convert modelA2.ml out.vtp` checked by VTK's own XML reader.

Every triangle of the file is a poly of the VTP, and its `surface` and `role`
cell arrays name the surface and role an independent scan of the .ml gives
(the box's parts lying flat at the top / bottom become horizons <box>_top /
<box>_bottom). Then the bad-input corpus on the command line: a non-zero exit,
the file:line message, no output file.
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "corpus"))
from write_cases import write_cases  # noqa: E402

SHARED = os.environ.get("BASINMESH_SHARED_DIR", "")
BIN = os.environ["BASINMESH_BIN"]
SOURCE = os.environ["BASINMESH_SOURCE_DIR"]
MODEL = os.path.join(SHARED, "data", "ringmesh", "modelA2.ml")
ROLES = {"horizon": 0, "fault": 1, "boundary": 2}


def scan(path):
    """Per TSurf object: name, and per TFACE part: triangles and stored z of its vertices."""
    objects, face_type, cur = [], {}, None
    zmin, zmax = float("inf"), float("-inf")
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "GOCAD" and t[1] in ("TSurf", "Tsurf"):
                cur = {"name": None, "parts": []}
                objects.append(cur)
            elif cur is None:
                if t[0] == "TFACE":
                    face_type.setdefault(t[3], t[2])
            elif t[0].startswith("name:") and cur["name"] is None:
                cur["name"] = line.split(":", 1)[1].strip()
            elif t[0] == "TFACE":
                cur["parts"].append({"triangles": 0, "z": set()})
            elif t[0] in ("VRTX", "PVRTX"):
                z = float(t[4])
                cur["parts"][-1]["z"].add(z)
                zmin, zmax = min(zmin, z), max(zmax, z)
            elif t[0] == "TRGL":
                cur["parts"][-1]["triangles"] += 1
    expected = {}  # surface name -> (role, triangles)
    for o in objects:
        ty = face_type[o["name"]]
        role = "fault" if "fault" in ty else "boundary" if "boundary" in ty else "horizon"
        if role != "boundary":
            expected[o["name"]] = (role, sum(p["triangles"] for p in o["parts"]))
            continue
        groups = {"top": 0, "bottom": 0, "rest": 0}
        for p in o["parts"]:
            key = "top" if p["z"] == {zmin} else "bottom" if p["z"] == {zmax} else "rest"
            groups[key] += p["triangles"]
        for key in ("top", "bottom"):
            if groups[key]:
                expected[o["name"] + "_" + key] = ("horizon", groups[key])
        if groups["rest"]:
            expected[o["name"]] = ("boundary", groups["rest"])
    return expected, sum(p["triangles"] for o in objects for p in o["parts"])


def check_vtp():
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    expected, total = scan(MODEL)
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.vtp")
        run = subprocess.run([BIN, "convert", MODEL, out], capture_output=True, text=True)
        assert run.returncode == 0, run.stderr
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(out)
        reader.Update()
        poly = reader.GetOutput()
    assert poly.GetNumberOfPolys() == total, (poly.GetNumberOfPolys(), total)
    first = poly.GetNumberOfVerts() + poly.GetNumberOfLines()
    surface = vtk_to_numpy(poly.GetCellData().GetArray("surface"))[first:]
    role = vtk_to_numpy(poly.GetCellData().GetArray("role"))[first:]
    names_array = poly.GetFieldData().GetAbstractArray("surface_names")
    names = [names_array.GetValue(i) for i in range(names_array.GetNumberOfValues())]
    assert sorted(names) == sorted(expected), (names, sorted(expected))
    for index, name in enumerate(names):
        want_role, want_triangles = expected[name]
        mask = surface == index
        assert int(mask.sum()) == want_triangles, (name, int(mask.sum()), want_triangles)
        assert set(role[mask].tolist()) == {ROLES[want_role]}, (name, set(role[mask].tolist()), want_role)
    print(f"modelA2.vtp: {total} triangles in {len(names)} surfaces, each with its surface and role")


def check_bad_input():
    with tempfile.TemporaryDirectory() as cases, tempfile.TemporaryDirectory() as tmp:
        written = dict(write_cases(os.path.join(SOURCE, "tests", "corpus", "gocad", "cases.yaml"), cases))
        for case, ext in (("missing_vertex.ts", ".vtu"), ("missing_vertex.ts", ".vtp"), ("truncated.ts", ".vtp"),
                          ("random_bytes.ts", ".vtp")):
            path = os.path.join(cases, case)
            out = os.path.join(tmp, "out" + ext)
            run = subprocess.run([BIN, "convert", path, out], capture_output=True, text=True)
            assert run.returncode != 0, (case, ext, run.stdout, run.stderr)
            assert not os.path.exists(out), (case, ext)
            if ext == ".vtp":
                message = written[path].split(":", 1)[1]  # without the display name
                assert path + ":" + message in run.stderr, (case, run.stderr)
            assert not os.listdir(tmp), os.listdir(tmp)
    print("bad input: non-zero exit, file:line message, no output file")


def main():
    check_bad_input()
    if not os.path.exists(MODEL):
        print("needs ../shared/data: absent")
        return 77
    check_vtp()
    return 0


if __name__ == "__main__":
    sys.exit(main())
