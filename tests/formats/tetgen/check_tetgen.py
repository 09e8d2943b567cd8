#!/usr/bin/python3
"""The tetgen executable reads what writers.tetgen and writers.tetgen_plc write.

BASINMESH_TETGEN_SAMPLE names tetgen_write_sample: it writes a tetrahedral block
(block.node/.ele/.face, 72 tetrahedra with a layer attribute and tagged boundary
triangles) and the PLC of a closed 2 x 2 x 2 surface (cube.poly, cube.smesh,
cube_split.poly), and prints both meshes as JSON. Then, with a parser of its own:
  * our .node/.ele hold the JSON's points bit for bit and tetrahedra whose
    volumes are all positive and add up to the block's;
  * `tetgen -rCNEF block` reconstructs the mesh from them: TetGen reports the
    same input points and tetrahedra and finds the mesh consistent;
  * `tetgen -rQ block` writes the mesh back (block.1.*): the same tetrahedra,
    and every one of our boundary triangles with its marker;
  * `tetgen -pQ` meshes each PLC: positive tetrahedra adding up to the cube's
    volume, our points first and unchanged, markers 1-3 on the boundary;
  * `basinmesh convert` of a bad corpus case fails with its message and writes
    nothing.
"""
import os
import shutil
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


def rows(path):
    """Number rows of a TetGen file: comments and blank lines dropped."""
    out = []
    for line in open(path):
        line = line.split("#", 1)[0].split()
        if line:
            out.append(line)
    return out


def read_nodes(path):
    r = rows(path)
    n = int(r[0][0])
    first = int(r[1][0])
    return first, [[float(v) for v in row[1:4]] for row in r[1:1 + n]]


def read_tets(path, first):
    r = rows(path)
    n = int(r[0][0])
    return [[int(v) - first for v in row[1:5]] for row in r[1:1 + n]]


def read_faces(path, first):
    r = rows(path)
    n, markers = int(r[0][0]), int(r[0][1])
    return [(tuple(sorted(int(v) - first for v in row[1:4])), int(row[4]) if markers else 0) for row in r[1:1 + n]]


def volume(p, t):
    a, b, c, d = (p[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    w = [d[k] - a[k] for k in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0


def tetgen(args, cwd):
    r = subprocess.run(["tetgen"] + args, cwd=cwd, capture_output=True, text=True, timeout=120)
    return r.returncode, r.stdout + r.stderr


def check_block(tmp, mesh):
    points = [mesh["points"][3 * i:3 * i + 3] for i in range(len(mesh["points"]) // 3)]
    first, nodes = read_nodes(os.path.join(tmp, "block.node"))
    check(first == 1, f"block.node starts at {first}")
    check(nodes == points, "block.node: points differ from the mesh")
    tets = read_tets(os.path.join(tmp, "block.ele"), first)
    conn = mesh["connectivity"]
    check(tets == [conn[4 * c:4 * c + 4] for c in range(len(conn) // 4)], "block.ele: tetrahedra differ")
    volumes = [volume(nodes, t) for t in tets]
    check(all(v > 0 for v in volumes), f"block.ele: non-positive volumes {min(volumes)}")
    check(abs(sum(volumes) - 12.0) < 1e-9, f"block.ele: volume {sum(volumes)}")

    code, out = tetgen(["-rCNEF", "block"], tmp)
    check(code == 0, f"tetgen -r: exit {code}\n{out}")
    check(f"Input points: {len(points)}\n" in out, f"tetgen -r: input points\n{out}")
    check(f"Input tetrahedra: {len(tets)}\n" in out, f"tetgen -r: input tetrahedra\n{out}")
    check("the mesh appears to be consistent" in out, f"tetgen -r: consistency\n{out}")
    check("Mesh boundaries connected correctly" in out, f"tetgen -r: boundary\n{out}")

    code, out = tetgen(["-rQ", "block"], tmp)
    check(code == 0, f"tetgen -rQ: exit {code}\n{out}")
    first1, nodes1 = read_nodes(os.path.join(tmp, "block.1.node"))
    check(nodes1 == points, "block.1.node: TetGen moved or renumbered points")
    check(read_tets(os.path.join(tmp, "block.1.ele"), first1) == tets, "block.1.ele: TetGen changed the tetrahedra")
    ours = set()
    offsets, fconn = mesh["face_offsets"], mesh["face_connectivity"]
    for f, tag in enumerate(mesh["face_tag"]):
        ours.add((tuple(sorted(fconn[offsets[f]:offsets[f + 1]])), tag + 1))
    theirs = set(read_faces(os.path.join(tmp, "block.1.face"), first1))
    check(ours <= theirs, f"block.1.face: {len(ours - theirs)} of our {len(ours)} tagged triangles missing")
    print(f"block: {len(points)} points, {len(tets)} tetrahedra, volume {sum(volumes)}, "
          f"{len(ours)} tagged triangles kept by tetgen -r")


def check_plc(tmp, mesh):
    points = [mesh["points"][3 * i:3 * i + 3] for i in range(len(mesh["points"]) // 3)]
    used = sorted(set(mesh["face_connectivity"]))
    for name in ["cube.poly", "cube.smesh", "cube_split.poly"]:
        work = os.path.join(tmp, name + ".d")  # alone: tetgen prefers a .poly beside a .smesh
        os.makedirs(work)
        shutil.copy(os.path.join(tmp, name), work)
        code, out = tetgen(["-pQ", name], work)
        check(code == 0, f"tetgen -pQ {name}: exit {code}\n{out}")
        stem = os.path.join(work, os.path.splitext(name)[0] + ".1")
        if not os.path.exists(stem + ".ele"):
            check(False, f"tetgen -pQ {name}: no output")
            continue
        first, nodes = read_nodes(stem + ".node")
        tets = read_tets(stem + ".ele", first)
        volumes = [volume(nodes, t) for t in tets]
        check(all(v > 0 for v in volumes), f"{name}: non-positive volume {min(volumes)}")
        check(abs(sum(volumes) - 8.0) < 1e-9, f"{name}: volume {sum(volumes)}, expected 8")
        check(nodes[:len(used)] == [points[i] for i in used], f"{name}: our points are not first and unchanged")
        markers = {m for _, m in read_faces(stem + ".face", first)}
        check(markers == {1, 2, 3}, f"{name}: markers {markers}")
        print(f"{name}: {len(nodes)} points, {len(tets)} tetrahedra, volume {sum(volumes)}")


def check_cli(tmp):
    binary, source = os.environ.get("BASINMESH_BIN"), os.environ.get("BASINMESH_SOURCE_DIR")
    if not binary or not source:
        check(False, "BASINMESH_BIN / BASINMESH_SOURCE_DIR not set")
        return
    corpus = os.path.join(source, "tests", "corpus", "tetgen")
    for case in ["index_out_of_range", "letter_coordinate", "empty_ele"]:
        work = os.path.join(tmp, "cli-" + case)
        os.makedirs(work)
        for ext in (".node", ".ele", ".face"):
            if os.path.exists(os.path.join(corpus, case + ext)):
                shutil.copy(os.path.join(corpus, case + ext), work)
        check_convert_refused(check, binary, case, os.path.join(work, case + ".ele"), os.path.join(work, "out.vtu"),
                              os.path.join(corpus, case + ".expected"))


def main():
    sample = sample_program("BASINMESH_TETGEN_SAMPLE")
    if shutil.which("tetgen") is None:
        print("the tetgen executable is not installed")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        meshes = write_samples(sample, tmp)
        check_block(tmp, meshes["block"])
        check_plc(tmp, meshes["cube"])
        check_cli(tmp)
    return report(failures)


if __name__ == "__main__":
    sys.exit(main())
