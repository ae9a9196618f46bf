# Steps per second of MuJoCo alone, the plant and the closed loop; scripts/bench
# sets them against mujoco-testspeed on the same scene.
if(TARGET aerobull_sim)
  add_executable(sim_benchmark sim_benchmark.cpp)
  target_link_libraries(sim_benchmark PRIVATE aerobull::sim aerobull::controller
                        benchmark::benchmark aerobull_warnings)
endif()
