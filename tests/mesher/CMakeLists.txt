# The mesher end to end, judged by an independent checker written apart from it. The end-to-end
# tests are split so that they run side by side (and each stays within its time under the sanitizers).
basinmesh_add_python_test(mesh_checker_selftest mesher/mesh_checker_selftest.py)
basinmesh_add_python_test(cgm_synthetic mesher/cgm_test.py -k synthetic)
basinmesh_add_python_test(cgm_models mesher/cgm_test.py -k modelA -k models)
basinmesh_add_python_test(cgm_optimisation mesher/cgm_test.py -k quality -k smoothing)
basinmesh_add_python_test(cgm_alignment mesher/cgm_test.py -k aligned)
basinmesh_add_python_test(cgm_bands mesher/cgm_test.py -k bands_dipping -k bands_three -k bands_oblique -k bands_fill
                          -k bands_fail -k bands_folded)
basinmesh_add_python_test(cgm_bands_models mesher/cgm_test.py -k bands_model -k bands_mesh)
basinmesh_add_python_test(cgm_bands_optimizer mesher/cgm_test.py -k bands_orthogonality)
# The slowest (up to a minute in release, five to twelve under the sanitizers): their code runs under the
# sanitizers in cgm_bands, cgm_alignment, layers and the smoothers' and optimizers' unit tests.
set_tests_properties(py_cgm_bands_models py_cgm_bands_optimizer py_cgm_optimisation PROPERTIES LABELS no_sanitizer)
basinmesh_add_python_test(unsealed mesher/unsealed_test.py)
basinmesh_add_python_test(isolated_fault_model mesher/isolated_fault_model_test.py)
basinmesh_add_python_test(fault_network mesher/fault_network_test.py)
basinmesh_add_python_test(isolated_fault mesher/isolated_fault_test.py)
basinmesh_add_python_test(layers mesher/layers_test.py -k Layering)
# modelA2, A4 and A5 at 10 cells per layer: half a million cells each, release speed only.
basinmesh_add_python_test(layers_models mesher/layers_test.py -k TenCellsPerLayerOnModels)
set_tests_properties(py_layers_models PROPERTIES LABELS no_sanitizer)
# 250 seeded random basins (faults across the box, isolated faults, networks): each meshes valid,
# conforming and of its exact volume, or is refused naming the place. Release speed only: two minutes.
basinmesh_add_python_test(random_basins mesher/random_basins_test.py)
set_tests_properties(py_random_basins PROPERTIES LABELS no_sanitizer TIMEOUT 900)
