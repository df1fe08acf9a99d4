# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++ -DICRENDER_FUZZ=ON.
# Run e.g.: build-fuzz/tests/fuzz/fuzz_scene_file -max_total_time=60 tests/fuzz/corpus/scene_file
foreach(target fuzz_scene_file fuzz_obj fuzz_cache_file fuzz_gltf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE icrender_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
