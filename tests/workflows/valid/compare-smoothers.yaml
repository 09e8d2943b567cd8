# Two smoothing weights of one optimised CGM chain compared side by side (analyzers.compare):
#   basinmesh run tests/workflows/valid/compare-smoothers.yaml --set compare.path=/tmp/compare.html
basinmesh: 1
name: compare-smoothers
stages:
  read:       { type: sources.synthetic,    params: { thicknesses: [250, 300, 200] } }
  unfold:     { type: unfolders.harmonic,   in: { model: read.model } }
  grid:       { type: gridders.coons,       in: { model: unfold.model }, params: { cells: [20, 20] } }
  match:      { type: matchers.nearest,     in: { grids: grid.grids } }
  map:        { type: mappers.barycentric,  in: { grids: match.grids } }
  align:      { type: aligners.relaxation,  in: { grids: map.grids } }
  smooth_uniform:     { type: smoothers.laplacian, in: { grids: align.grids }, params: { weights: uniform } }
  smooth_cotangent:   { type: smoothers.laplacian, in: { grids: align.grids }, params: { weights: cotangent } }
  assemble_uniform:   { type: assemblers.columns,  in: { grids: smooth_uniform.grids } }
  assemble_cotangent: { type: assemblers.columns,  in: { grids: smooth_cotangent.grids } }
  fill_uniform:       { type: fillers.tetgen,      in: { mesh: assemble_uniform.mesh } }
  fill_cotangent:     { type: fillers.tetgen,      in: { mesh: assemble_cotangent.mesh } }
  quality_uniform:    { type: analyzers.quality,   in: { mesh: fill_uniform.mesh, grids: smooth_uniform.grids } }
  quality_cotangent:  { type: analyzers.quality,   in: { mesh: fill_cotangent.mesh, grids: smooth_cotangent.grids } }
  compare:
    type: analyzers.compare
    in: { reports: [quality_uniform.report, quality_cotangent.report] }
    params: { path: out/compare-smoothers.html }
