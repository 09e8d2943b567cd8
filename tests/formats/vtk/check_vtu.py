#!/usr/bin/python3
"""Independent readers of what writers.vtu writes: VTK's Python bindings and meshio.

BASINMESH_VTK_SAMPLE names the vtk_write_sample program: it writes a small mixed
mesh (hexahedron, wedge, pyramid, tetrahedron) to a VTU plus its _faces.vtp, in
each encoding of writers.vtu (zlib-compressed appended, raw appended, ascii), and
prints the mesh as JSON. Both readers must return exactly those points (bit for
bit), cells, arrays and field data.
"""
import json
import os
import subprocess
import sys
import tempfile

# VTK cell type -> meshio cell block name.
MESHIO_TYPES = {10: "tetra", 12: "hexahedron", 13: "wedge", 14: "pyramid"}
# meshio orders a wedge's nodes as Gmsh does (first triangle's normal inwards): VTK's 0 2 1 3 5 4.
MESHIO_ORDER = {13: [0, 2, 1, 3, 5, 4]}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def texts(values):
    """Text stored as '\\0'-terminated UTF-8 bytes (a UInt8 array)."""
    data = bytes(int(v) for v in values)
    check(data.endswith(b"\0"), f"text not terminated: {data!r}")
    return [t.decode("utf-8") for t in data.split(b"\0")[:-1]]


def cells_of(expected):
    offsets, connectivity = expected["offsets"], expected["connectivity"]
    return [connectivity[offsets[i]:offsets[i + 1]] for i in range(len(offsets) - 1)]


def check_with_vtk(path, expected, np):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import VTK_DOUBLE
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader

    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()

    points = vtk_to_numpy(grid.GetPoints().GetData())
    check(grid.GetPoints().GetDataType() == VTK_DOUBLE, "vtk: points are not Float64")
    check(np.array_equal(points.ravel(), np.array(expected["points"], dtype=np.float64)), "vtk: points differ")
    types = [grid.GetCellType(c) for c in range(grid.GetNumberOfCells())]
    check(types == expected["cell_types"], f"vtk: cell types {types}")
    for c, nodes in enumerate(cells_of(expected)):
        ids = grid.GetCell(c).GetPointIds()
        got = [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
        check(got == nodes, f"vtk: cell {c} nodes {got}, expected {nodes}")

    for where, data in (("point_data", grid.GetPointData()), ("cell_data", grid.GetCellData())):
        for a in expected[where]:
            array = data.GetArray(a["name"])
            check(array is not None, f"vtk: no {where} array {a['name']}")
            if array is None:
                continue
            check(array.GetNumberOfComponents() == a["components"], f"vtk: {a['name']} components")
            check(np.array_equal(vtk_to_numpy(array).ravel(), np.array(a["values"])), f"vtk: {a['name']} values")
    cell_type = grid.GetCellData().GetArray("cell_type")
    check(cell_type is not None and list(vtk_to_numpy(cell_type)) == expected["cell_types"], "vtk: cell_type array")

    fields = grid.GetFieldData()
    check(texts(vtk_to_numpy(fields.GetArray("face_tag_names"))) == expected["face_tag_names"], "vtk: face_tag_names")
    check(texts(vtk_to_numpy(fields.GetArray("crs_name"))) == [expected["crs"]["name"]], "vtk: crs_name")
    check(texts(vtk_to_numpy(fields.GetArray("crs_axis_units"))) == expected["crs"]["axis_units"], "vtk: crs_axis_units")
    check(list(vtk_to_numpy(fields.GetArray("crs_z_was_depth"))) == [int(expected["crs"]["z_was_depth"])],
          "vtk: crs_z_was_depth")
    check(texts(vtk_to_numpy(fields.GetArray("faces_file"))) == [os.path.basename(expected["faces_file"])],
          "vtk: faces_file")

    faces_reader = vtkXMLPolyDataReader()
    faces_reader.SetFileName(expected["faces_file"])
    faces_reader.Update()
    faces = faces_reader.GetOutput()
    mesh_ids = vtk_to_numpy(faces.GetPointData().GetArray("mesh_point_id"))
    face_points = vtk_to_numpy(faces.GetPoints().GetData())
    fo, fc = expected["face_offsets"], expected["face_connectivity"]
    check(faces.GetNumberOfPolys() == len(fo) - 1, "vtk: face count")
    for f in range(faces.GetNumberOfCells()):
        ids = faces.GetCell(f).GetPointIds()
        local = [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
        check([int(mesh_ids[i]) for i in local] == fc[fo[f]:fo[f + 1]], f"vtk: face {f} nodes")
        check(np.array_equal(face_points[local], points[mesh_ids[local]]), f"vtk: face {f} points")
    check(list(vtk_to_numpy(faces.GetCellData().GetArray("face_tag"))) == expected["face_tag"], "vtk: face_tag")
    names = faces.GetFieldData().GetAbstractArray("face_tag_names")
    check(names is not None and [names.GetValue(i) for i in range(names.GetNumberOfValues())]
          == expected["face_tag_names"], "vtk: faces' face_tag_names")


def check_with_meshio(path, expected, np):
    import meshio

    mesh = meshio.read(path)
    check(mesh.points.dtype == np.float64, f"meshio: points are {mesh.points.dtype}")
    check(np.array_equal(mesh.points.ravel(), np.array(expected["points"], dtype=np.float64)), "meshio: points differ")

    blocks = [(b.type, [list(map(int, c)) for c in b.data]) for b in mesh.cells]
    cells = [(MESHIO_TYPES[t], [[n[i] for i in MESHIO_ORDER.get(t, range(len(n)))]])
             for t, n in zip(expected["cell_types"], cells_of(expected))]
    check(blocks == cells, f"meshio: cells {blocks}, expected {cells}")

    for a in expected["cell_data"]:
        got = mesh.cell_data.get(a["name"])
        check(got is not None, f"meshio: no cell array {a['name']}")
        if got is not None:
            check(np.array_equal(np.concatenate([g.reshape(len(g), -1) for g in got]).ravel(), np.array(a["values"])),
                  f"meshio: cell array {a['name']}")
    got = mesh.cell_data.get("cell_type")
    check(got is not None and np.concatenate(got).tolist() == expected["cell_types"], "meshio: cell_type")
    for a in expected["point_data"]:
        got = mesh.point_data.get(a["name"])
        check(got is not None and np.array_equal(got.ravel(), np.array(a["values"])), f"meshio: point array {a['name']}")
    check(texts(mesh.field_data["face_tag_names"]) == expected["face_tag_names"], "meshio: face_tag_names")
    check(texts(mesh.field_data["crs_axis_units"]) == expected["crs"]["axis_units"], "meshio: crs_axis_units")


# writers.vtu's encodings: what each file shows (mark, present).
ENCODINGS = {
    "default": [(b'compressor="vtkZLibDataCompressor"', True), (b'<AppendedData encoding="raw">', True)],
    "compressed": [(b'compressor="vtkZLibDataCompressor"', True), (b'<AppendedData encoding="raw">', True)],
    "appended": [(b"compressor=", False), (b'<AppendedData encoding="raw">', True), (b'format="appended"', True)],
    "ascii": [(b"compressor=", False), (b"<AppendedData", False), (b'format="ascii"', True)],
}


def main():
    sample = os.environ.get("BASINMESH_VTK_SAMPLE")
    if not sample or not os.path.exists(sample):
        print("failed: BASINMESH_VTK_SAMPLE does not name the vtk_write_sample program (run through ctest)")
        return 1
    try:
        import numpy as np
        import meshio  # noqa: F401
        import vtkmodules.vtkIOXML  # noqa: F401
    except ImportError as e:  # scripts/setup.sh installs python3-vtk9 and python3-meshio
        print(f"failed: {e}")
        return 1

    with tempfile.TemporaryDirectory() as folder:
        for encoding, marks in ENCODINGS.items():
            path = os.path.join(folder, f"sample_{encoding}.vtu")
            args = [sample, path] + ([encoding] if encoding != "default" else [])
            run = subprocess.run(args, capture_output=True, text=True)
            if run.returncode != 0:
                print(f"vtk_write_sample {encoding} failed ({run.returncode}): {run.stderr}")
                return 1
            expected = json.loads(run.stdout)
            for file in (path, expected["faces_file"]):
                head = open(file, "rb").read()
                for mark, present in marks:
                    check((mark in head) == present,
                          f"{encoding}: {os.path.basename(file)} {'lacks' if present else 'has'} {mark!r}")
            before = len(failures)
            check_with_vtk(path, expected, np)
            check_with_meshio(path, expected, np)
            failures[before:] = [f"{encoding}: {f}" for f in failures[before:]]

    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("ok: VTK and meshio read the VTU back exactly, in every encoding")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
