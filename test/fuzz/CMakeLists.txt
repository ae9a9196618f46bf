# Fuzz targets, one file each defining LLVMFuzzerTestOneInput. With AEROBULL_FUZZ (the fuzz
# preset, clang) each links libFuzzer's main as fuzz_NAME for scripts/fuzz; in every other preset
# each links replay_main.cpp instead, and the test fuzz_NAME_replay feeds it every seed
# (seeds.txt) and every regression input (regressions/NAME/: inputs that once crashed or hung).
option(AEROBULL_FUZZ "Build the libFuzzer targets (clang, -fsanitize=fuzzer)" OFF)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt seed_lines REGEX "^[a-z0-9]+ ")

function(aerobull_add_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  if(AEROBULL_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${F_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_${name}_replay)
    add_executable(${target} ${F_SOURCES} replay_main.cpp)
    set(seeds "")
    foreach(line IN LISTS seed_lines)
      if(line MATCHES "^${name} (.+)$")
        file(GLOB matched ${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_1})
        list(APPEND seeds ${matched})
      endif()
    endforeach()
    add_test(NAME ${target} COMMAND ${target} ${seeds}
             ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    # assimp's leaks on malformed meshes are suppressed (lsan_suppressions.txt says why)
    set_tests_properties(${target} PROPERTIES LABELS fast TIMEOUT 120 ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt")
  endif()
  target_link_libraries(${target} PRIVATE ${F_LIBS} aerobull_warnings)
  target_compile_definitions(${target} PRIVATE AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

aerobull_add_fuzz_target(dynamixel1 SOURCES dynamixel1_fuzz.cpp LIBS aerobull::hw_io)
aerobull_add_fuzz_target(dynamixel2 SOURCES dynamixel2_fuzz.cpp LIBS aerobull::hw_io)
aerobull_add_fuzz_target(scenario SOURCES scenario_fuzz.cpp LIBS aerobull::scenario_core)
if(TARGET aerobull_sweep)
  aerobull_add_fuzz_target(grid SOURCES grid_fuzz.cpp LIBS aerobull::sweep)
endif()
if(TARGET aerobull_model_tools)
  aerobull_add_fuzz_target(urdf SOURCES urdf_fuzz.cpp LIBS aerobull::model_tools)
  aerobull_add_fuzz_target(mesh SOURCES mesh_fuzz.cpp LIBS aerobull::model_tools)
endif()
