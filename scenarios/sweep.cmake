# aerobull sweep: grids over scenario parameters, a thread-pool executor, shards and their merge,
# Slurm job arrays, sweep outputs and maps. Included from CMakeLists.txt beside this file once
# the `aerobull` target exists.
add_library(aerobull_sweep
  src/sweep/grid.cpp
  src/sweep/sweep_result.cpp
  src/sweep/executor.cpp
  src/sweep/point_stability.cpp
  src/sweep/sweep_progress.cpp
  src/sweep/sweep_outputs.cpp
  src/sweep/sweep_plots.cpp
  src/sweep/slurm.cpp
)
add_library(aerobull::sweep ALIAS aerobull_sweep)
target_include_directories(aerobull_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(aerobull_sweep PUBLIC aerobull::runner
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads aerobull::process
                      aerobull_stability  # the optional modes per point
                      aerobull_warnings aerobull_cold_code)

# the command line of the subsystem: registerSweepCommands (app/sweep_command.cpp) and the
# commands it dispatches to
target_sources(aerobull PRIVATE app/sweep_local.cpp app/sweep_slurm.cpp)
target_link_libraries(aerobull PRIVATE aerobull::sweep)
