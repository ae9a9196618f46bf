# ctest install_into_temp_prefix: cmake --install into PREFIX, then PREFIX/bin/aerobull run case2
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
# the shipped (calibrated) plant every scenario starts from
if(NOT EXISTS ${PREFIX}/share/aerobull/models/plant.yaml)
  message(FATAL_ERROR "the shipped plant share/aerobull/models/plant.yaml was not installed")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/run_case2_check.cmake)
aerobull_check_runs_case2(${PREFIX}/bin/aerobull ${PREFIX} ${PREFIX}/out/case2 "installed")
message(STATUS "installed aerobull ran case2 from ${PREFIX}")
