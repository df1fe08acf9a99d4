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

# Link-time optimisation in optimised builds (not the sanitizer ones): calls between the parts'
# libraries (Vec3 arguments, small accessors) are inlined across files; images stay bit-identical.
option(ICRENDER_LTO "Link-time optimisation in Release and RelWithDebInfo builds" ON)
if(ICRENDER_LTO AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$"
   AND NOT (ICRENDER_TSAN OR ICRENDER_ASAN OR ICRENDER_FUZZ))
  include(CheckIPOSupported)
  check_ipo_supported(RESULT icr_lto_supported OUTPUT icr_lto_why LANGUAGES CXX)
  if(icr_lto_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "icrender: no link-time optimisation: ${icr_lto_why}")
  endif()
endif()

find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)  # Debian's libtinygltf-dev: a shared library, images left to OpenImageIO
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake package names /usr/include/opencv4; pkg-config does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# The built-in codec (core/builtin_codec.h): JPEG reading, EXR and PNG writing without the image
# module, through the libraries OpenImageIO uses for them.
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)

# jemalloc for the executables that render, with huge pages (src/cli/malloc_conf.cpp). Off in the
# sanitizer builds: their runtimes replace malloc themselves.
if(ICRENDER_TSAN OR ICRENDER_ASAN OR ICRENDER_FUZZ)
  set(jemalloc_default OFF)
else()
  set(jemalloc_default ON)
endif()
option(ICRENDER_JEMALLOC "Link the executables that render against jemalloc (transparent huge pages)" ${jemalloc_default})
add_library(icr_malloc INTERFACE)
if(ICRENDER_JEMALLOC AND NOT jemalloc_default)
  message(FATAL_ERROR "ICRENDER_JEMALLOC cannot be combined with a sanitizer build")
endif()
if(ICRENDER_JEMALLOC)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
  target_sources(icr_malloc INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/malloc_conf.cpp)
  target_link_libraries(icr_malloc INTERFACE PkgConfig::JEMALLOC)
endif()

# One static library per part, stacked one way (each depends only on parts listed before it):
#   core < scene < accel < light < cache < gi < film < tasks < render < view < cli
# A part's include root holds only a link to its own folder, and a part sees the roots of the
# parts it depends on, so an #include that runs the wrong way finds no file and fails to build.
function(icr_part name)
  cmake_parse_arguments(P "" "DIR" "SOURCES;DEPENDS;LIBS" ${ARGN})
  if(NOT P_DIR)
    set(P_DIR src/${name})
  endif()
  set(root ${CMAKE_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${P_DIR} ${root}/${name} SYMBOLIC)
  add_library(icr_${name} STATIC ${P_SOURCES})
  target_include_directories(icr_${name} PUBLIC ${root})
  list(TRANSFORM P_DEPENDS PREPEND icr_)
  target_link_libraries(icr_${name} PUBLIC ${P_DEPENDS} ${P_LIBS})
endfunction()

icr_part(core LIBS TBB::tbb Threads::Threads ${CMAKE_DL_LIBS} PkgConfig::JPEG PkgConfig::PNG PkgConfig::OPENEXR
  SOURCES src/core/sampling.cpp src/core/error.cpp src/core/atomic_file.cpp src/core/progress.cpp src/core/image_codec.cpp
          src/core/builtin_codec.cpp src/core/module.cpp src/core/large_buffer.cpp src/core/worker_threads.cpp)
set_target_properties(icr_core PROPERTIES POSITION_INDEPENDENT_CODE ON)  # the image module links it too

# The image module: the only code that links OpenImageIO (hundreds of shared libraries, slow to load),
# dlopen'ed on first use (core/image_codec.h); it lives beside the icrender executable (installed:
# lib/icrender/, core/module.h).
add_library(icrender_oiio MODULE src/oiio/oiio_codec.cpp)
target_link_libraries(icrender_oiio PRIVATE icr_core PkgConfig::OIIO)
set_target_properties(icrender_oiio PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

icr_part(scene DEPENDS core LIBS tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
  SOURCES src/scene/assets.cpp src/scene/camera.cpp src/scene/texture.cpp src/scene/texture_loads.cpp src/scene/mesh.cpp
          src/scene/json_reader.cpp src/scene/scene_desc.cpp src/scene/scene.cpp src/scene/bsdf.cpp src/scene/pbr.cpp
          src/scene/gltf.cpp)
icr_part(accel DEPENDS core scene LIBS embree TBB::tbb SOURCES src/accel/accel.cpp src/accel/ray_log.cpp)
icr_part(light DEPENDS core scene accel SOURCES src/light/lights.cpp src/light/emitter_groups.cpp src/light/lobe_light.cpp)
icr_part(cache DEPENDS core LIBS TBB::tbb
  SOURCES src/cache/octree.cpp src/cache/candidates.cpp src/cache/record_weights.cpp src/cache/cache.cpp src/cache/tra.cpp src/cache/lck.cpp src/cache/lw.cpp
          src/cache/wf.cpp src/cache/cache_file.cpp)
icr_part(gi DEPENDS core scene accel light cache SOURCES src/gi/record_compute.cpp src/gi/hessian.cpp src/gi/path_tracer.cpp src/gi/camera_path.cpp)
icr_part(film DEPENDS core SOURCES src/film/film.cpp src/film/image_io.cpp)
icr_part(tasks DIR tasks DEPENDS core scene accel light cache gi film LIBS TBB::tbb
  SOURCES tasks/tile_trace.cpp tasks/cached_indirect.cpp tasks/irradiance_evaluate.cpp tasks/cache_insert.cpp
          tasks/tile_loop.cpp tasks/tile_records.cpp tasks/deterministic_pass.cpp)
icr_part(render DEPENDS core scene accel light cache gi film tasks LIBS TBB::tbb nlohmann_json::nlohmann_json
  SOURCES src/render/renderer.cpp src/render/animation.cpp src/render/stats.cpp src/render/deterministic_frame.cpp
          src/render/cluster.cpp)

# The MPI module: the only code that links MPI, dlopen'ed by the CLI only when mpirun started the
# process (render/cluster.h). Without an MPI library at build time it is not built, and icrender
# runs as one process.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no libmpi_cxx
find_package(MPI COMPONENTS CXX QUIET)
option(ICRENDER_MPI "Build the MPI module (needs libopenmpi-dev)" ${MPI_CXX_FOUND})
if(ICRENDER_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
  add_library(icrender_mpi MODULE src/mpi/mpi_cluster.cpp)
  target_include_directories(icrender_mpi PRIVATE ${CMAKE_BINARY_DIR}/include/core ${CMAKE_BINARY_DIR}/include/cache
                             ${CMAKE_BINARY_DIR}/include/film ${CMAKE_BINARY_DIR}/include/render)
  target_link_libraries(icrender_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(icrender_mpi PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

# The viewer (`icrender view`): an HTTP server (cpp-httplib) over progressive renders, and its
# page, data/viewer/, compiled in as bytes (cmake/embed_files.cmake) so that it needs no path.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB icr_viewer_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/viewer/*)
set(icr_viewer_assets ${CMAKE_BINARY_DIR}/generated/viewer_assets.cpp)
add_custom_command(OUTPUT ${icr_viewer_assets}
  COMMAND ${CMAKE_COMMAND} -DOUT=${icr_viewer_assets} "-DFILES=${icr_viewer_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${icr_viewer_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding data/viewer/ into the viewer" VERBATIM)
icr_part(view DEPENDS render LIBS PkgConfig::HTTPLIB PkgConfig::PNG nlohmann_json::nlohmann_json
  SOURCES src/view/view_session.cpp src/view/view_server.cpp src/view/camera_json.cpp src/view/png_encode.cpp
          src/view/scene_export.cpp ${icr_viewer_assets})

# Everything below the CLI, for the tests, perf/ tools and fuzzers.
add_library(icrender_core INTERFACE)
target_link_libraries(icrender_core INTERFACE icr_render)
target_compile_definitions(icrender_core INTERFACE ICRENDER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(icrender_core icrender_oiio)

icr_part(cli DEPENDS render view LIBS CLI11::CLI11 SOURCES src/cli/options.cpp src/cli/render_command.cpp src/cli/view_command.cpp src/cli/cli.cpp)
target_compile_definitions(icr_cli PRIVATE ICRENDER_VERSION="${PROJECT_VERSION}")
# --version names OpenImageIO's version from its header alone: no library is loaded for it.
target_include_directories(icr_cli PRIVATE $<TARGET_PROPERTY:PkgConfig::OIIO,INTERFACE_INCLUDE_DIRECTORIES>)
add_executable(icrender src/cli/main.cpp)
target_link_libraries(icrender PRIVATE icr_cli icr_malloc)
add_dependencies(icrender icrender_oiio)
if(ICRENDER_MPI)
  add_dependencies(icrender icrender_mpi)
endif()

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

# The build folder's own configuration, never installed: beside each of its executables,
# icrender-assets.txt ends the asset search path (scene/assets.h) with ../shared/scenes from the
# working directory and beside the source tree, and the executables below build/ (tests/, perf/)
# find the modules through links beside them (core/module.h looks in the executable's folder first).
cmake_path(SET icr_shared_scenes NORMALIZE "${CMAKE_CURRENT_SOURCE_DIR}/../shared/scenes")
function(icr_build_tree_folder dir)
  file(MAKE_DIRECTORY ${dir})
  file(WRITE ${dir}/icrender-assets.txt "../shared/scenes\n${icr_shared_scenes}\n")
  if(NOT dir STREQUAL CMAKE_BINARY_DIR)
    foreach(module icrender_oiio icrender_mpi)
      if(TARGET ${module})
        file(RELATIVE_PATH target ${dir} ${CMAKE_BINARY_DIR}/lib${module}.so)
        file(CREATE_LINK ${target} ${dir}/lib${module}.so SYMBOLIC)
      endif()
    endforeach()
  endif()
endfunction()
icr_build_tree_folder(${CMAKE_BINARY_DIR})
if(ICRENDER_BENCHMARKS)
  icr_build_tree_folder(${CMAKE_BINARY_DIR}/perf)
endif()
if(ICRENDER_TESTS)
  icr_build_tree_folder(${CMAKE_BINARY_DIR}/tests)
endif()

# Installing (cmake --install build --prefix P, or the Debian package below): bin/icrender, its
# modules in lib/icrender/ (found from bin/ at run time), the READMEs in share/doc/icrender/ and
# the viewer's page in share/icrender/viewer/ once the source tree has one. Nothing installed
# names a path of the build machine (tests/install.sh checks).
install(TARGETS icrender RUNTIME DESTINATION bin)
install(TARGETS icrender_oiio LIBRARY DESTINATION lib/icrender)
if(ICRENDER_MPI)
  install(TARGETS icrender_mpi LIBRARY DESTINATION lib/icrender)
endif()
install(FILES README.md DESTINATION share/doc/icrender)
install(FILES scenes/README.md DESTINATION share/doc/icrender/scenes)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/data/viewer)
  install(DIRECTORY data/viewer/ DESTINATION share/icrender/viewer)
endif()
option(ICRENDER_INSTALL_PERF "Install the perf/ tools (icrender-compare, -lockstep, -raylimit) to bin/" OFF)
if(ICRENDER_INSTALL_PERF)
  if(NOT ICRENDER_BENCHMARKS)
    message(FATAL_ERROR "ICRENDER_INSTALL_PERF needs ICRENDER_BENCHMARKS")
  endif()
  install(TARGETS icrender-compare icrender-lockstep icrender-raylimit RUNTIME DESTINATION bin)
endif()

# The Debian package (cpack -G DEB in the build folder): its Depends are computed by
# dpkg-shlibdeps from every ELF file in it, the modules in lib/icrender/ included.
set(CPACK_PACKAGE_NAME icrender)
set(CPACK_PACKAGE_VENDOR icrender)
set(CPACK_PACKAGE_CONTACT "icrender developers <icrender@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "global-illumination renderer built around a shared irradiance cache")
set(CPACK_PACKAGE_INSTALL_DIRECTORY icrender)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "openmpi-bin, ffmpeg")  # mpirun; --video
include(CPack)
