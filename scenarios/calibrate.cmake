# aerobull calibrate: fits scalar sweep parameters to per-phase targets with NLopt (BOBYQA or
# Sbplx), each evaluation a set of scenario runs on the sweep's thread pool. Included from
# CMakeLists.txt beside this file once the `aerobull` and sweep targets exist. Without NLopt
# (Debian: libnlopt-cxx-dev, in scripts/setup) the command reports that it is not built.
target_sources(aerobull PRIVATE app/calibrate_command.cpp)
find_package(NLopt 2.7 CONFIG QUIET)
if(TARGET aerobull_sweep AND (TARGET NLopt::nlopt_cxx OR TARGET NLopt::nlopt))
  add_library(aerobull_calibration
    src/calibration/optimizer.cpp
    src/calibration/residuals.cpp
    src/calibration/calibration_loader.cpp
    src/calibration/evaluator.cpp
    src/calibration/calibrate.cpp
  )
  add_library(aerobull::calibration ALIAS aerobull_calibration)
  target_include_directories(aerobull_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  if(TARGET NLopt::nlopt_cxx)
    set(aerobull_nlopt NLopt::nlopt_cxx)
  else()
    set(aerobull_nlopt NLopt::nlopt)
  endif()
  target_link_libraries(aerobull_calibration PUBLIC aerobull::sweep
                        PRIVATE ${aerobull_nlopt} yaml-cpp nlohmann_json::nlohmann_json
                        aerobull_warnings aerobull_cold_code)
  target_link_libraries(aerobull PRIVATE aerobull::calibration)
  target_compile_definitions(aerobull PRIVATE AEROBULL_WITH_CALIBRATION=1)
else()
  message(STATUS "aerobull calibrate: NLopt not found (libnlopt-cxx-dev); the command is a stub")
endif()
