# perf/: tools and Google Benchmark microbenchmarks. Timings are never ctest results.
add_executable(icrender-compare imgcompare.cpp)
target_link_libraries(icrender-compare PRIVATE icrender_core)
