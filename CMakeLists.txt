# icrender: a global-illumination renderer built around a shared irradiance cache.
cmake_minimum_required(VERSION 3.20)
project(icrender VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)

option(ICRENDER_TSAN "Build with ThreadSanitizer" OFF)
option(ICRENDER_ASAN "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(ICRENDER_TSAN)
  add_compile_options(-fsanitize=thread -g -O1)
  add_link_options(-fsanitize=thread)
endif()
option(ICRENDER_FUZZ "Build the libFuzzer targets (clang) with ASan + UBSan" OFF)
if(ICRENDER_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ICRENDER_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake package names /usr/include/opencv4; pkg-config does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(icrender_core STATIC
  src/core/sampling.cpp
  src/scene/error.cpp
  src/scene/assets.cpp
  src/scene/camera.cpp
  src/scene/texture.cpp
  src/scene/mesh.cpp
  src/scene/scene_desc.cpp
  src/scene/scene.cpp
  src/accel/accel.cpp
  src/light/lights.cpp
  src/gi/record_compute.cpp
  src/gi/path_tracer.cpp
  src/cache/octree.cpp
  src/cache/cache.cpp
  src/cache/tra.cpp
  src/cache/lck.cpp
  src/cache/lw.cpp
  src/cache/wf.cpp
  src/cache/cache_file.cpp
  src/render/film.cpp
  src/render/image_io.cpp
  src/render/renderer.cpp
  src/render/animation.cpp
  src/render/stats.cpp
  src/render/progress.cpp
  tasks/tile_trace.cpp
  tasks/irradiance_evaluate.cpp
  tasks/cache_insert.cpp
  tasks/task_graph.cpp
)
target_include_directories(icrender_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(icrender_core PUBLIC TBB::tbb embree tinyobjloader::tinyobjloader
  nlohmann_json::nlohmann_json PkgConfig::OIIO)
target_compile_definitions(icrender_core PUBLIC
  ICRENDER_VERSION="${PROJECT_VERSION}"
  ICRENDER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(icrender src/cli/main.cpp)
target_link_libraries(icrender PRIVATE icrender_core CLI11::CLI11)

if(ICRENDER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# perf/ first: the tests check its lockstep benchmark when it is built.
option(ICRENDER_BENCHMARKS "Build the perf/ tools and Google Benchmark microbenchmarks" ON)
if(ICRENDER_BENCHMARKS)
  add_subdirectory(perf)
endif()

option(ICRENDER_TESTS "Build the tests" ON)
if(ICRENDER_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
