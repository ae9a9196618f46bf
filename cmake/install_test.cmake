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
execute_process(COMMAND ${PREFIX}/bin/aerobull run case2 --out ${PREFIX}/out/case2 --no-plots
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
# 0 = all stable, 1 = completed with an unstable phase: both are results
if(NOT (rc EQUAL 0 OR rc EQUAL 1) OR NOT EXISTS ${PREFIX}/out/case2/summary.json)
  message(FATAL_ERROR "installed aerobull run case2 failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "installed aerobull ran case2 from ${PREFIX}")
