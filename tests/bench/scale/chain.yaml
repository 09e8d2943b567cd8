# The scale chain of tests/bench/scale/versus_gmsh.sh: ten layers of 200 m over a 10 km x 6 km box
# (sources.synthetic, resolution 50 m), no fault unless --set basin.fault_x=... gives some, one Coons grid
# of grid.cells per horizon, stacked into hexahedra and written by writers.msh with only its path set (ASCII MSH
# 4.1; --set write.binary=true for binary).
basinmesh: 1
name: scale
stages:
  basin:
    type: sources.synthetic
    params:
      name: scale
      top: 0
      thicknesses: [200, 200, 200, 200, 200, 200, 200, 200, 200, 200]
      fold_amplitude: 0
      resolution: 50
      fault_x: []
      fault_y: []
      fault_strike: []
      fault_dip: []
      fault_throw: []
  unfold:   { type: unfolders.harmonic,  in: { model: basin.model } }
  grid:     { type: gridders.coons,      in: { model: unfold.model }, params: { cells: [1000, 1000] } }
  match:    { type: matchers.nearest,    in: { grids: grid.grids } }
  map:      { type: mappers.barycentric, in: { grids: match.grids } }
  assemble: { type: assemblers.columns,  in: { grids: map.grids } }
  fill:     { type: fillers.tetgen,      in: { mesh: assemble.mesh } }
  write:    { type: writers.msh,         in: { mesh: fill.mesh }, params: { path: "${cwd}/scale.msh" } }
