# One test executable per concept. Every test has one tier label and a timeout (tests.cmake):
#   unit   well under a second each, no whole render;
#   image  renders (small ones) checked against references, closed forms or each other;
#   slow   longer renders and soaks: run by `ctest -C slow` (and CI), not by a plain `ctest`.
# Further labels pick suites: "cli" (the icrender command in-process), "scenes" (../shared/scenes),
# "stress" (the concurrency tests that .ci/run also builds under ThreadSanitizer), "mpi".
# PROCESSORS is the cores a test keeps busy (ctest -j counts them); RUN_SERIAL runs it alone,
# for a test that oversubscribes the machine on purpose (8 or 64 threads).
find_package(GTest REQUIRED)
# Every test's main(): GoogleTest's, then oneTBB's workers joined before exit (test_main.cpp).
add_library(icr_test_main STATIC test_main.cpp)
target_link_libraries(icr_test_main PRIVATE icrender_core GTest::gtest)

function(icr_test name)
  cmake_parse_arguments(T "RUN_SERIAL" "TIMEOUT;PROCESSORS" "LABELS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE icr_test_main icrender_core GTest::gtest)
  target_compile_definitions(${name} PRIVATE ICRENDER_BIN="$<TARGET_FILE:icrender>"
                             ICRENDER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(${name} icrender)
  if("slow" IN_LIST T_LABELS)
    add_test(NAME ${name} COMMAND ${name} CONFIGURATIONS slow)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(NOT ("unit" IN_LIST T_LABELS OR "image" IN_LIST T_LABELS OR "slow" IN_LIST T_LABELS))
    message(FATAL_ERROR "icr_test(${name}): give it a tier label: unit, image or slow")
  endif()
  if(NOT T_TIMEOUT)
    message(FATAL_ERROR "icr_test(${name}): give it a TIMEOUT in seconds")
  endif()
  if(NOT T_PROCESSORS)
    set(T_PROCESSORS 1)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} PROCESSORS ${T_PROCESSORS}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(T_RUN_SERIAL)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL ON)
  endif()
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/tests.cmake)
