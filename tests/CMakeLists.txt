# One test executable per concept; labels pick suites: "unit", "image", "cli", "scenes",
# "stress" (the concurrency tests that .ci/run also builds under ThreadSanitizer).
find_package(GTest REQUIRED)

function(icr_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE icrender_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ICRENDER_BIN="$<TARGET_FILE:icrender>"
                             ICRENDER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(${name} icrender)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/tests.cmake)
