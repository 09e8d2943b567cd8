# unfolders.projection: the horizons' plan view, fault gaps closed; the sewing and the checks are
# unfolders.harmonic's (basinmesh_unfold_core).
basinmesh_add_plugin(unfolders_projection SOURCES projection_stage.cpp LIBRARIES basinmesh_unfold_core)
