# Seed 001's mesh adaptation to a function, on the square [-1, 1]^2:
#   f(x, y) = 10 x^3 + y^3 + atan2(0.01, sin(5 y) - 2 x), whose front along 2 x = sin(5 y) is 0.005 wide.
# From a 5 x 5 mesh, four passes of: sample f, recover its Hessian, make the metric, remesh in it.
#   basinmesh run workflows/adapt-analytic.yaml
#     -> adapt-analytic/mesh.vtu (the adapted mesh at z = 0, point array f: f at the vertices); the log gives
#        the points per pass and the L2 error of the P1 field on a 1000 x 1000 grid
# lp: 2 is the metric that minimises the L2 error for its number of points; --set adapt.lp=0 gives the
# seed's own (L-infinity) metric, then adapt.error is the interpolation error an edge makes (try 0.25).
basinmesh: 1
name: adapt-analytic
stages:
  read:  { type: readers.poly,                params: { path: ../share/models/square-5x5.poly } }
  start: { type: triangulators.from_boundary, in: { graph: read.graph } }
  adapt: { type: adapters.metric,             in: { mesh: start.mesh },
           params: { function: "10*x^3 + y^3 + atan2(0.01, sin(5*y) - 2*x)", lp: 2, error: 0.025, passes: 4,
                     error_grid: 1000 } }
  write: { type: writers.vtu_2d,              in: { mesh: adapt.mesh }, params: { path: "${cwd}/adapt-analytic/mesh.vtu" } }
