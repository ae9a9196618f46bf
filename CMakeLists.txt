cmake_minimum_required(VERSION 3.25)
project(aerobull VERSION 0.1.0 DESCRIPTION "AEROBULL simulation testbed" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# controller/ needs Eigen alone; this option builds it and its tests with every other
# dependency out of reach (see cmake/poison), which is how CI proves it.
option(AEROBULL_CONTROLLER_ONLY "Build only controller/ and its tests" OFF)
# The modules beside the controller, in dependency order (scenarios/ links what exists of the
# others); a developer may narrow the list while one is in progress.
set(AEROBULL_MODULES "sim;hw;render;models;scenarios" CACHE STRING "Modules to build besides controller")
option(AEROBULL_BENCHMARKS "Build the Google Benchmark programs" ON)
# GoogleTest's and Eigen's headers cost ~2 s each in every test file's compile; precompiled once
# they are read in a fraction of that (test/CMakeLists.txt, the module tests only).
option(AEROBULL_TEST_PCH "Precompile GoogleTest and Eigen once for the module tests" ON)

include(cmake/Warnings.cmake)
include(cmake/ColdCode.cmake)
include(CTest)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
if(AEROBULL_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Most of the build time is template code (Eigen, nlohmann::json, CLI11, GoogleTest, Fast DDS)
# generated again in every file: every target compiles as unity batches of up to 8 files
# (scripts/test and scripts/demo on 2 cores). Names in an anonymous namespace must therefore be
# unique within a target; fastddsgen's generated code is built file by file (cmake/Dds.cmake).
set(CMAKE_UNITY_BUILD ON)
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

add_subdirectory(controller)

if(NOT AEROBULL_CONTROLLER_ONLY)
  foreach(module IN LISTS AEROBULL_MODULES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
endif()

add_subdirectory(test)
