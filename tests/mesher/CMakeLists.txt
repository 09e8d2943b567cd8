# The mesher end to end, judged by an independent checker written apart from it.
basinmesh_add_python_test(mesh_checker_selftest mesher/mesh_checker_selftest.py)
basinmesh_add_python_test(cgm mesher/cgm_test.py)
