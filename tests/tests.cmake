# The test list: name and labels. Add a line per new tests/test_*.cpp.
icr_test(test_furnace LABELS unit image)
icr_test(test_direct_lighting LABELS unit image)
icr_test(test_cache_stress LABELS stress)
icr_test(test_bad_input LABELS cli)
icr_test(test_gradients LABELS unit)
icr_test(test_irradiance_cache LABELS image)
icr_test(test_scene_load LABELS scenes)
icr_test(test_cache_variants LABELS image)
