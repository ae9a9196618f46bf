# aerobull sweep: grid loader (no simulation), executor/shards/merge/outputs on a 5-point grid,
# the command line end to end, and a real single-node Slurm (slow).
aerobull_add_test(NAME sweep_grid_test SOURCES grid_test.cpp LIBS aerobull::sweep LABELS fast)
target_compile_definitions(sweep_grid_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

aerobull_add_test(NAME sweep_test SOURCES sweep_test.cpp LIBS aerobull::sweep aerobull_stability
                  LABELS fast)
target_compile_definitions(sweep_test PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME aerobull_sweep_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh
         $<TARGET_FILE:aerobull> ${PROJECT_SOURCE_DIR})
set_tests_properties(aerobull_sweep_cli PROPERTIES LABELS fast TIMEOUT 120)

# exit 77: Slurm cannot start here (packages missing, no root): reported as skipped, not passed
add_test(NAME aerobull_sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh
         $<TARGET_FILE:aerobull> ${PROJECT_SOURCE_DIR})
set_tests_properties(aerobull_sweep_slurm PROPERTIES LABELS slow TIMEOUT 300 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)
