# Seed 001's automatic triangulation of a square: its boundary points alone (100 per side) give the mesh
# size, the interior is filled by splitting every edge longer than its ends' weights and smoothed:
#   basinmesh run workflows/square-from-boundary.yaml
#     -> square-from-boundary/mesh.vtu (triangles for ParaView, point array h: the local size)
#        square-from-boundary/mesh.poly, .node, .ele (Triangle's files, the side labels on the segments)
# Your domain: --set read.path=domain.poly (closed segment loops; a loop inside another is a hole);
# the seed's own splitting rule: --set mesh.split_ratio=1.
basinmesh: 1
name: square-from-boundary
stages:
  read:  { type: readers.poly,                params: { path: ../share/models/unit-square.poly } }
  mesh:  { type: triangulators.from_boundary, in: { graph: read.graph } }
  vtu:   { type: writers.vtu_2d,              in: { mesh: mesh.mesh }, params: { path: "${cwd}/square-from-boundary/mesh.vtu" } }
  poly:  { type: writers.poly,                in: { mesh: mesh.mesh }, params: { path: "${cwd}/square-from-boundary/mesh.poly" } }
