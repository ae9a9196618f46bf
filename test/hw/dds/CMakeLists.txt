# The DDS link of hw/ (cmake/Dds.cmake): wire format, loopback pub/sub, the offboard
# handshake, and interoperability with Eclipse Cyclone DDS (an independent implementation).
aerobull_add_test(NAME hw_dds_cdr_golden_test SOURCES dds_cdr_golden_test.cpp
                  LIBS aerobull::px4_msgs_fastdds LABELS fast)
aerobull_add_test(NAME hw_dds_offboard_handshake_test SOURCES offboard_handshake_test.cpp
                  LIBS aerobull::hw_dds LABELS fast)
aerobull_add_test(NAME hw_dds_loopback_test SOURCES dds_loopback_test.cpp
                  LIBS aerobull::hw_dds LABELS fast TIMEOUT 120
                  ENVIRONMENT ${AEROBULL_FASTDDS_TEST_ENVIRONMENT})
# not a test: the latency benchmark (README "DDS link")
add_executable(hw_dds_latency_bench dds_latency_bench.cpp)
target_link_libraries(hw_dds_latency_bench PRIVATE aerobull::hw_dds aerobull_warnings)

# Interoperability with Eclipse Cyclone DDS (cyclonedds-dev, cyclonedds-tools' idlc): a C
# program built from the same IDL, in another process. Skipped with a message without Cyclone.
find_package(CycloneDDS QUIET)
find_program(AEROBULL_CYCLONE_IDLC idlc)
if(CycloneDDS_FOUND AND AEROBULL_CYCLONE_IDLC)
  set(_cyclone_gen ${CMAKE_CURRENT_BINARY_DIR}/cyclone_gen)
  set(_cyclone_sources)
  foreach(msg VehicleOdometry ActuatorMotors)
    add_custom_command(
      OUTPUT ${_cyclone_gen}/${msg}.c ${_cyclone_gen}/${msg}.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${_cyclone_gen}
      COMMAND ${AEROBULL_CYCLONE_IDLC} -x final -o ${_cyclone_gen} ${PROJECT_SOURCE_DIR}/hw/idl/px4_msgs/msg/${msg}.idl
      DEPENDS ${PROJECT_SOURCE_DIR}/hw/idl/px4_msgs/msg/${msg}.idl
      COMMENT "Cyclone idlc ${msg}.idl"
      VERBATIM)
    list(APPEND _cyclone_sources ${_cyclone_gen}/${msg}.c)
  endforeach()
  add_executable(hw_dds_cyclone_peer cyclone_peer.c ${_cyclone_sources})
  target_include_directories(hw_dds_cyclone_peer PRIVATE ${_cyclone_gen})
  target_link_libraries(hw_dds_cyclone_peer PRIVATE CycloneDDS::ddsc)
  target_compile_options(hw_dds_cyclone_peer PRIVATE -Wall -Wextra)

  # the peer starts through the project's process library (render/process, no render deps)
  if(NOT TARGET aerobull_process)
    add_subdirectory(${PROJECT_SOURCE_DIR}/render/process ${PROJECT_BINARY_DIR}/render/process)
  endif()
  aerobull_add_test(NAME hw_dds_cyclone_interop_test SOURCES dds_cyclone_interop_test.cpp
                    LIBS aerobull::hw_dds aerobull::process LABELS fast TIMEOUT 120
                    ENVIRONMENT ${AEROBULL_FASTDDS_TEST_ENVIRONMENT})
  add_dependencies(hw_dds_cyclone_interop_test hw_dds_cyclone_peer)
  target_compile_definitions(hw_dds_cyclone_interop_test PRIVATE
    AEROBULL_CYCLONE_PEER="$<TARGET_FILE:hw_dds_cyclone_peer>")
else()
  message(STATUS "aerobull: Cyclone DDS interoperability test skipped: needs cyclonedds-dev and "
                 "cyclonedds-tools (scripts/setup installs them)")
endif()
