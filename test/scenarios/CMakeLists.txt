aerobull_add_test(NAME scenario_core_test
  SOURCES scenario_loader_test.cpp metrics_test.cpp golden_test.cpp reference_generator_test.cpp
          sample_spool_test.cpp plot_data_test.cpp
  LIBS aerobull::scenario_core LABELS fast)
target_compile_definitions(scenario_core_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET aerobull)
  aerobull_add_test(NAME runner_test SOURCES runner_test.cpp status_line_test.cpp
                    LIBS aerobull::runner LABELS fast)
  target_compile_definitions(runner_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_test(NAME aerobull_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
           $<TARGET_FILE:aerobull> ${PROJECT_SOURCE_DIR})
  set_tests_properties(aerobull_cli PROPERTIES LABELS fast TIMEOUT 120)
  add_test(NAME aerobull_interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh
           $<TARGET_FILE:aerobull> ${PROJECT_SOURCE_DIR})
  set_tests_properties(aerobull_interrupt PROPERTIES LABELS fast TIMEOUT 120)
  if(TARGET aerobull_render)
    add_test(NAME aerobull_cli_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_render_test.sh
             $<TARGET_FILE:aerobull> ${PROJECT_SOURCE_DIR})
    set_tests_properties(aerobull_cli_render PROPERTIES LABELS fast TIMEOUT 180)
  endif()

  # regression check of the paper's curves against the golden files (scenarios/golden/README.md)
  foreach(case case1 case2 case2_direct)
    add_test(NAME golden_${case} COMMAND aerobull check ${case}
             --golden ${PROJECT_SOURCE_DIR}/scenarios/golden/${case}.json)
    set_tests_properties(golden_${case} PROPERTIES LABELS slow TIMEOUT 600)
  endforeach()
endif()

foreach(subsystem sweep sitl calibration stability)
  if(TARGET aerobull AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${subsystem}/CMakeLists.txt)
    add_subdirectory(${subsystem})
  endif()
endforeach()
add_subdirectory(analysis)
