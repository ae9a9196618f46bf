# Scenarios: schema and loader, references, metrics, outputs (no simulator), then the runner
# and the `aerobull` command line (with the simulator).
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# gnuplot and the Slurm tools start through render/'s process library (render/process/); a
# build without render/ still gets that library
if(NOT TARGET aerobull_process)
  add_subdirectory(${PROJECT_SOURCE_DIR}/render/process ${PROJECT_BINARY_DIR}/render/process)
endif()

add_library(aerobull_scenario_core
  src/multi_message_error.cpp
  src/scenario_loader.cpp
  src/reference_generator.cpp
  src/metrics.cpp
  src/sample_spool.cpp
  src/outputs.cpp
  src/phase_metrics_json.cpp
  src/gnuplot.cpp
  src/plots.cpp
  src/plot_data.cpp
  src/golden.cpp
  src/oscillation_json.cpp
)
add_library(aerobull::scenario_core ALIAS aerobull_scenario_core)
target_include_directories(aerobull_scenario_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerobull_scenario_core PUBLIC aerobull::controller aerobull::plant_options
                      aerobull_analysis  # the per-phase statistics, oscillation, verdict
                      nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp aerobull::process aerobull_warnings aerobull_cold_code)

if(TARGET aerobull_sim)
  add_library(aerobull_runner src/runner.cpp src/scenario_plant.cpp src/sample_recorder.cpp
              src/failure_monitor.cpp src/progress.cpp src/status_line.cpp
              src/verdict_noise.cpp)
  add_library(aerobull::runner ALIAS aerobull_runner)
  target_include_directories(aerobull_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(aerobull_runner PUBLIC aerobull::scenario_core aerobull::sim
                        PRIVATE aerobull_warnings)

  add_executable(aerobull app/main.cpp app/run_command.cpp app/render_command.cpp
                 app/report_command.cpp app/sweep_command.cpp app/model_command.cpp
                 app/sitl_command.cpp app/interrupt.cpp app/staged_output.cpp)
  target_link_libraries(aerobull PRIVATE aerobull::runner CLI11::CLI11 nlohmann_json::nlohmann_json
                        aerobull_warnings aerobull_cold_code)
  if(TARGET aerobull_render)
    target_link_libraries(aerobull PRIVATE aerobull::render)
    target_compile_definitions(aerobull PRIVATE AEROBULL_WITH_RENDER=1)
  endif()
  if(TARGET aerobull_model_tools)  # models/: URDF check and import (urdfdom, assimp)
    target_link_libraries(aerobull PRIVATE aerobull::model_tools)
    target_compile_definitions(aerobull PRIVATE AEROBULL_WITH_MODEL_TOOLS=1)
  endif()
  # where the shipped models and scenarios are found unless --models / --scenarios say otherwise:
  # <prefix>/share/aerobull for an installed copy, else this source tree (app/data_root.cpp).
  target_sources(aerobull PRIVATE app/data_root.cpp)
  target_compile_definitions(aerobull PRIVATE AEROBULL_BUILD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  include(${PROJECT_SOURCE_DIR}/cmake/Install.cmake)
endif()

# the sweep (aerobull sweep) and software-in-the-loop (aerobull sitl, needs hw/) subsystems keep
# their build descriptions beside their sources
foreach(subsystem sweep sitl calibrate stability)
  if(TARGET aerobull AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${subsystem}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${subsystem}.cmake)
  endif()
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/analysis.cmake)
