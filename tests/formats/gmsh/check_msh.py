#!/usr/bin/python3
"""Gmsh and meshio read what writers.msh writes.

BASINMESH_MSH_SAMPLE names msh_write_sample: it writes a few MSH files (a mixed
mesh with one cell of each type, hexahedral and tetrahedral blocks, a mesh
without layers), each as ASCII and as binary MSH (<stem>_binary.msh), into a
folder and prints each mesh as JSON. From that JSON this
script counts, on its own, the elements of every Gmsh type and of every
physical group, then checks that
  * `gmsh FILE -check` reads every node and element and warns about nothing
    (it warns "Element N has negative volume" for an inverted element);
  * Gmsh re-saves the file as MSH 2.2 with the same elements per type and per
    physical group (parsed here with a few lines of Python);
  * meshio reads the same points bit for bit, the same cells per type and
    groups, and every volume element has a positive volume computed here from
    meshio's nodes;
  * meshio reads each binary file as the same points, cells and arrays as its
    ASCII twin;
  * `basinmesh convert` of a bad MSH fails with the corpus message and leaves no
    output, and of a good one writes a VTU.
"""
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "support"))
from testing import check_convert_refused, report, sample_program, write_samples  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


# VTK cell type -> Gmsh element type; faces by node count.
GMSH_OF_VTK = {10: 4, 12: 5, 13: 6, 14: 7}
GMSH_OF_FACE = {3: 2, 4: 3}
MESHIO_OF_GMSH = {2: "triangle", 3: "quad", 4: "tetra", 5: "hexahedron", 6: "wedge", 7: "pyramid"}
NODES_OF_GMSH = {2: 3, 3: 4, 4: 4, 5: 8, 6: 6, 7: 5}


def number_name(v):
    return str(int(v)) if float(v).is_integer() else repr(v)


def expected_counts(mesh):
    """(elements per Gmsh type, elements per physical group name) from the mesh as JSON."""
    types, groups = {}, {}
    layer = next((a["values"] for a in mesh["cell_data"] if a["name"] == "layer"), None)
    for c, vtk in enumerate(mesh["cell_types"]):
        t = GMSH_OF_VTK[vtk]
        types[t] = types.get(t, 0) + 1
        name = "layer_" + number_name(layer[c]) if layer else "volume"
        groups[(3, name)] = groups.get((3, name), 0) + 1
    offsets = mesh["face_offsets"]
    for f, tag in enumerate(mesh["face_tag"]):
        t = GMSH_OF_FACE[offsets[f + 1] - offsets[f]]
        types[t] = types.get(t, 0) + 1
        name = mesh["face_tag_names"][tag] if tag >= 0 else "untagged_faces"
        groups[(2, name)] = groups.get((2, name), 0) + 1
    return types, groups


def read_msh22(path):
    """Elements per type and per physical group of an MSH 2.2 ASCII file."""
    lines = open(path).read().split("\n")
    names, types, groups = {}, {}, {}
    i = 0
    while i < len(lines):
        if lines[i] == "$PhysicalNames":
            for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
                dim, tag, name = line.split(" ", 2)
                names[(int(dim), int(tag))] = name.strip('"')
        if lines[i] == "$Elements":
            for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
                v = [int(x) for x in line.split()]
                t, physical = v[1], v[3]
                types[t] = types.get(t, 0) + 1
                dim = 3 if t in (4, 5, 6, 7) else 2
                key = (dim, names.get((dim, physical), str(physical)))
                groups[key] = groups.get(key, 0) + 1
        i += 1
    return types, groups


def tet_volume(a, b, c, d):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    w = [d[k] - a[k] for k in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0


# Each element type cut into tetrahedra that are positive for a positive element, in Gmsh's node
# order (the prism's first triangle turns towards the element, so this differs from VTK's wedge).
TETS_OF = {
    "tetra": [(0, 1, 2, 3)],
    "hexahedron": [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)],
    "wedge": [(0, 1, 2, 3), (2, 1, 4, 3), (2, 4, 5, 3)],
    "pyramid": [(0, 1, 2, 4), (0, 2, 3, 4)],
}


def check_gmsh(path, mesh, types, groups):
    name = os.path.basename(path)
    r = subprocess.run(["gmsh", path, "-check"], capture_output=True, text=True, timeout=120)
    out = r.stdout + r.stderr
    check(r.returncode == 0, f"gmsh -check {name}: exit {r.returncode}\n{out}")
    bad = [line for line in out.splitlines() if line.startswith(("Warning", "Error"))]
    check(not bad, f"gmsh -check {name}: {bad}")
    nodes = re.search(r"Info\s*:\s*(\d+) nodes", out)
    elements = re.search(r"Info\s*:\s*(\d+) elements", out)
    check(nodes and int(nodes.group(1)) == len(mesh["points"]) // 3, f"gmsh -check {name}: nodes {nodes}")
    check(elements and int(elements.group(1)) == sum(types.values()), f"gmsh -check {name}: elements {elements}")

    resaved = path + ".v22.msh"
    r = subprocess.run(["gmsh", path, "-0", "-format", "msh22", "-o", resaved], capture_output=True, text=True,
                       timeout=120)
    check(r.returncode == 0 and os.path.exists(resaved), f"gmsh re-save {name}: {r.stdout}{r.stderr}")
    if os.path.exists(resaved):
        got_types, got_groups = read_msh22(resaved)
        check(got_types == types, f"gmsh re-save {name}: types {got_types}, expected {types}")
        check(got_groups == groups, f"gmsh re-save {name}: groups {got_groups}, expected {groups}")


def check_meshio(path, mesh, types, groups):
    import meshio
    import numpy as np

    name = os.path.basename(path)
    m = meshio.read(path)
    check(np.array_equal(m.points.ravel(), np.array(mesh["points"], dtype=np.float64)), f"meshio {name}: points differ")
    got_types = {}
    for block in m.cells:
        t = {v: k for k, v in MESHIO_OF_GMSH.items()}[block.type]
        got_types[t] = got_types.get(t, 0) + len(block.data)
        check(block.data.shape[1] == NODES_OF_GMSH[t], f"meshio {name}: {block.type} nodes")
    check(got_types == types, f"meshio {name}: types {got_types}, expected {types}")
    group_name = {(int(v[1]), int(v[0])): k for k, v in m.field_data.items()}
    got_groups = {}
    for block, physical in zip(m.cells, m.cell_data["gmsh:physical"]):
        dim = 3 if block.type in TETS_OF else 2
        for p in physical:
            key = (dim, group_name.get((dim, int(p)), str(p)))
            got_groups[key] = got_groups.get(key, 0) + 1
    check(got_groups == groups, f"meshio {name}: groups {got_groups}, expected {groups}")
    volumes = []
    for block in m.cells:
        for nodes in block.data if block.type in TETS_OF else []:
            p = m.points[nodes]
            volumes.append(sum(tet_volume(p[a], p[b], p[c], p[d]) for a, b, c, d in TETS_OF[block.type]))
    check(len(volumes) == len(mesh["cell_types"]), f"meshio {name}: {len(volumes)} volume elements")
    check(all(v > 0 for v in volumes), f"meshio {name}: volumes {volumes}")
    for a in mesh["point_data"]:
        got = m.point_data.get(a["name"])
        check(got is not None and np.array_equal(np.asarray(got).ravel(), np.array(a["values"])),
              f"meshio {name}: point data {a['name']}")
    return volumes


def check_binary_twin(tmp, name):
    """meshio reads <stem>_binary.msh as it reads <stem>.msh."""
    import meshio
    import numpy as np

    ascii_name = name.replace("_binary.msh", ".msh")
    a, b = meshio.read(os.path.join(tmp, ascii_name)), meshio.read(os.path.join(tmp, name))
    check(np.array_equal(a.points, b.points), f"meshio {name}: points differ from {ascii_name}")
    check([c.type for c in a.cells] == [c.type for c in b.cells], f"meshio {name}: cell blocks differ")
    for ca, cb in zip(a.cells, b.cells):
        check(np.array_equal(ca.data, cb.data), f"meshio {name}: {ca.type} connectivity differs")
    check(sorted(a.cell_data) == sorted(b.cell_data), f"meshio {name}: cell data {sorted(b.cell_data)}")
    for key in a.cell_data:
        for da, db in zip(a.cell_data[key], b.cell_data.get(key, [])):
            check(np.array_equal(np.asarray(da), np.asarray(db), equal_nan=True), f"meshio {name}: cell data {key}")
    check(sorted(a.point_data) == sorted(b.point_data), f"meshio {name}: point data {sorted(b.point_data)}")
    check(a.field_data.keys() == b.field_data.keys(), f"meshio {name}: physical names {b.field_data}")


def check_cli(tmp):
    binary = os.environ.get("BASINMESH_BIN")
    source = os.environ.get("BASINMESH_SOURCE_DIR")
    if not binary or not source:
        check(False, "BASINMESH_BIN / BASINMESH_SOURCE_DIR not set")
        return
    corpus = os.path.join(source, "tests", "corpus", "msh")
    for case in ["letter_in_coordinate", "missing_node", "empty", "random_bytes"]:
        check_convert_refused(check, binary, case, os.path.join(corpus, case + ".msh"),
                              os.path.join(tmp, f"{case}.vtu"), os.path.join(corpus, case + ".expected"))
    out = os.path.join(tmp, "mixed.vtu")
    r = subprocess.run([binary, "convert", os.path.join(tmp, "mixed.msh"), out], capture_output=True, text=True,
                       timeout=60)
    check(r.returncode == 0 and os.path.exists(out), f"convert mixed.msh: {r.returncode} {r.stderr}")


def main():
    sample = sample_program("BASINMESH_MSH_SAMPLE")
    with tempfile.TemporaryDirectory() as tmp:
        meshes = write_samples(sample, tmp)
        for name, mesh in meshes.items():
            path = os.path.join(tmp, name)
            types, groups = expected_counts(mesh)
            check_gmsh(path, mesh, types, groups)
            volumes = check_meshio(path, mesh, types, groups)
            if name.endswith("_binary.msh"):
                check_binary_twin(tmp, name)
            print(f"{name}: {len(mesh['points']) // 3} nodes, types {types}, groups {groups}, "
                  f"min volume {min(volumes):.6g}")
        check_cli(tmp)
    return report(failures)


if __name__ == "__main__":
    sys.exit(main())
