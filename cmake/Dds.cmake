# The DDS link of hw/ (hw/include/aerobull/hw/dds/): the px4_msgs v1.15 IDL of hw/idl/ compiled
# by fastddsgen at build time into aerobull_px4_msgs_fastdds (generated code, built without the
# project's warning flags), and aerobull_hw_dds (our code, with them) on eProsima Fast DDS.
# Optional at configure time only: without libfastrtps-dev or fastddsgen the DDS targets are
# skipped with a message; scripts/setup installs both, so CI builds them.
# Sets AEROBULL_HAVE_DDS.
set(AEROBULL_HAVE_DDS OFF)
find_package(fastcdr QUIET)
find_package(fastrtps QUIET)
find_program(AEROBULL_FASTDDSGEN fastddsgen)
if(NOT fastcdr_FOUND OR NOT fastrtps_FOUND OR NOT AEROBULL_FASTDDSGEN)
  message(STATUS "aerobull: DDS link skipped: needs libfastrtps-dev and fastddsgen "
                 "(fastrtps found: ${fastrtps_FOUND}, fastddsgen: ${AEROBULL_FASTDDSGEN}); "
                 "scripts/setup installs them")
  return()
endif()
set(AEROBULL_HAVE_DDS ON)

# the message types the loop uses, one IDL file each (hw/idl/README.md names their source)
set(AEROBULL_PX4_MSGS VehicleOdometry ActuatorMotors OffboardControlMode VehicleCommand
                      VehicleStatus)
set(AEROBULL_PX4_IDL_DIR ${PROJECT_SOURCE_DIR}/hw/idl/px4_msgs/msg)
set(_gen_dir ${PROJECT_BINARY_DIR}/generated/fastdds/px4_msgs/msg)
set(_gen_sources)
set(_gen_outputs)
set(_idl_files)
foreach(msg IN LISTS AEROBULL_PX4_MSGS)
  list(APPEND _gen_outputs ${_gen_dir}/${msg}.cxx ${_gen_dir}/${msg}.h
       ${_gen_dir}/${msg}PubSubTypes.cxx ${_gen_dir}/${msg}PubSubTypes.h)
  list(APPEND _gen_sources ${_gen_dir}/${msg}.cxx ${_gen_dir}/${msg}PubSubTypes.cxx)
  list(APPEND _idl_files ${AEROBULL_PX4_IDL_DIR}/${msg}.idl)
endforeach()
# one fastddsgen (Java) run for every IDL file: the JVM start is most of its time, and two
# runs at once crashed it
add_custom_command(
  OUTPUT ${_gen_outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}
  COMMAND ${AEROBULL_FASTDDSGEN} -replace -d ${_gen_dir} ${_idl_files}
          > ${_gen_dir}/fastddsgen.log
  DEPENDS ${_idl_files}
  COMMENT "fastddsgen px4_msgs (${AEROBULL_PX4_MSGS})"
  VERBATIM)

# generated code: no project warning flags (it is not ours to fix)
add_library(aerobull_px4_msgs_fastdds STATIC ${_gen_sources})
add_library(aerobull::px4_msgs_fastdds ALIAS aerobull_px4_msgs_fastdds)
# generated code, file by file: its files may share names in their anonymous namespaces
set_target_properties(aerobull_px4_msgs_fastdds PROPERTIES UNITY_BUILD OFF)
set_target_properties(aerobull_px4_msgs_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(aerobull_px4_msgs_fastdds PRIVATE -w)
target_include_directories(aerobull_px4_msgs_fastdds SYSTEM PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/fastdds>)
target_link_libraries(aerobull_px4_msgs_fastdds PUBLIC fastrtps fastcdr)

add_library(aerobull_hw_dds
  ${PROJECT_SOURCE_DIR}/hw/src/dds/dds_topics.cpp
  ${PROJECT_SOURCE_DIR}/hw/src/dds/dds_participant.cpp
  ${PROJECT_SOURCE_DIR}/hw/src/dds/px4_dds_convert.cpp
  ${PROJECT_SOURCE_DIR}/hw/src/dds/dds_state_source.cpp
  ${PROJECT_SOURCE_DIR}/hw/src/dds/dds_actuator_sink.cpp
  ${PROJECT_SOURCE_DIR}/hw/src/dds/offboard_handshake.cpp
)
add_library(aerobull::hw_dds ALIAS aerobull_hw_dds)
target_include_directories(aerobull_hw_dds PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/hw/include>)
target_link_libraries(aerobull_hw_dds PUBLIC aerobull::hw aerobull::px4_msgs_fastdds
  PRIVATE aerobull_warnings)
target_compile_features(aerobull_hw_dds PUBLIC cxx_std_17)
