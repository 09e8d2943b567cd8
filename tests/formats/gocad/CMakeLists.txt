# GOCAD: readers.gocad, writers.tsurf and builders.model against the ringmesh
# models (an independent line scan gives the counts), the bad-input corpus in
# tests/corpus/gocad/cases.yaml, and a Python check in which VTK's own reader opens the
# VTP that `basinmesh convert modelA2.ml` writes.
basinmesh_add_gtest(gocad
  SOURCES gocad_reader_test.cpp gocad_roundtrip_test.cpp gocad_corpus_test.cpp
  LIBRARIES basinmesh_gocad_core basinmesh_format_common yaml-cpp)
add_dependencies(test_gocad basinmesh_plugin_gocad)

basinmesh_add_python_test(gocad_convert formats/gocad/check_convert.py)
