# perf/: tools and Google Benchmark microbenchmarks. Timings are never ctest results.
add_executable(icrender-compare imgcompare.cpp)
target_link_libraries(icrender-compare PRIVATE icrender_core)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_cache bench_cache.cpp)
  target_link_libraries(bench_cache PRIVATE icrender_core benchmark::benchmark)
endif()

# Animation benchmark: cache variants rendered frame by frame in one process (perf/animation).
add_executable(icrender-lockstep lockstep.cpp)
target_link_libraries(icrender-lockstep PRIVATE icrender_core CLI11::CLI11 icr_malloc)

# The ray-casting limit of a render's own rays (perf/raylimit).
add_executable(icrender-raylimit raylimit.cpp)
target_link_libraries(icrender-raylimit PRIVATE icrender_core CLI11::CLI11 icr_malloc)

# Where a sequence of viewer views adds records: newly visible surfaces or made again (perf/viewer).
add_executable(icrender-view-reuse view_reuse.cpp)
target_link_libraries(icrender-view-reuse PRIVATE icrender_core icr_view CLI11::CLI11 icr_malloc)
