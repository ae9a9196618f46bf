# aerobull calibrate: the optimizer against known optima, residual arithmetic, the file loader,
# a real calibration on short_push, and the command line end to end.
if(TARGET aerobull_calibration)
  aerobull_add_test(NAME calibration_unit_test
    SOURCES optimizer_test.cpp residuals_test.cpp calibration_loader_test.cpp
    LIBS aerobull::calibration LABELS fast TIMEOUT 60)
  target_compile_definitions(calibration_unit_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  aerobull_add_test(NAME calibration_end_to_end_test SOURCES calibrate_end_to_end_test.cpp
    LIBS aerobull::calibration LABELS fast TIMEOUT 120)
  target_compile_definitions(calibration_end_to_end_test
                             PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_test(NAME aerobull_calibrate_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_cli_test.sh
           $<TARGET_FILE:aerobull> ${PROJECT_SOURCE_DIR})
  set_tests_properties(aerobull_calibrate_cli PROPERTIES LABELS fast TIMEOUT 120)
endif()
