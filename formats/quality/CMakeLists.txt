# writers.quality: quality reports as JSON or CSV.
basinmesh_add_plugin(quality_report SOURCES quality_writer.cpp)
