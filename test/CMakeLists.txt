# Tests mirror the module folders. Each test binary links only what it tests: a controller test
# cannot link MuJoCo.
include(GoogleTest)

# aerobull_add_test(NAME name SOURCES ... LIBS ... LABELS fast|slow [TIMEOUT s])
# Debian's libfastrtps 2.9 frees a statistics reader it allocated as a larger type
# (new-delete-type-mismatch inside the library, on every DataReader's deletion), which ASan
# aborts on; the tests that run Fast DDS (also in the processes they start) switch that one check
# off and keep every other one of the asan preset's options.
set(AEROBULL_FASTDDS_TEST_ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0")

# ENVIRONMENT: extra NAME=VALUE pairs for the test's process.
function(aerobull_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main aerobull_warnings)
  if(aerobull_use_test_pch)
    target_precompile_headers(${T_NAME} REUSE_FROM aerobull_test_pch)
  endif()
  if("slow" IN_LIST T_LABELS)
    add_dependencies(aerobull_slow_tests ${T_NAME})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "${T_ENVIRONMENT}" DISCOVERY_TIMEOUT 60)
endfunction()

# What the tests not labelled fast need (scripts/test builds only this in the release stage):
# the test executables with a slow test, and the command the script tests run.
add_custom_target(aerobull_slow_tests)

# the controller's tests without it: they prove what controller/ compiles with (and one of them
# builds Eigen with EIGEN_RUNTIME_NO_MALLOC, which a shared header would not have)
set(aerobull_use_test_pch OFF)
add_subdirectory(controller)
if(NOT AEROBULL_CONTROLLER_ONLY)
  if(AEROBULL_TEST_PCH)
    # the donor of the shared precompiled header: an empty file with the tests' flags; a test
    # whose flags differ (GCC checks them) reads the headers as text instead, only slower
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch_donor.cpp "")
    add_library(aerobull_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch_donor.cpp)
    target_link_libraries(aerobull_test_pch PRIVATE GTest::gtest Eigen3::Eigen aerobull_warnings)
    target_precompile_headers(aerobull_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core>
                              <Eigen/Geometry>)
    set(aerobull_use_test_pch ON)
  endif()
  foreach(module IN LISTS AEROBULL_MODULES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endif()
if(TARGET aerobull_hw_io AND TARGET aerobull_scenario_core)
  add_subdirectory(fuzz)  # the fuzz targets' replays (scripts/fuzz runs the targets)
endif()
if(AEROBULL_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(TARGET aerobull)
  add_dependencies(aerobull_slow_tests aerobull)
endif()
