# hw/ tests. The device-side tests link aerobull::hw_io only (no controller); the loop tests
# link aerobull::hw, which brings the controller.

aerobull_add_test(NAME hw_dynamixel_protocol1_test SOURCES dynamixel_protocol1_test.cpp
                  LIBS aerobull::hw_io LABELS fast)
aerobull_add_test(NAME hw_dynamixel_protocol2_test SOURCES dynamixel_protocol2_test.cpp
                  LIBS aerobull::hw_io LABELS fast)
aerobull_add_test(NAME hw_dynamixel_bus_test SOURCES dynamixel_bus_test.cpp
                  LIBS aerobull::hw_io LABELS fast)
aerobull_add_test(NAME hw_unit_maps_test SOURCES unit_maps_test.cpp
                  LIBS aerobull::hw_io LABELS fast)
aerobull_add_test(NAME hw_serial_transport_test SOURCES serial_transport_test.cpp
                  LIBS aerobull::hw_io LABELS fast TIMEOUT 60)
aerobull_add_test(NAME hw_servo_emulator_test SOURCES servo_emulator_test.cpp
                  LIBS aerobull::hw_io LABELS fast TIMEOUT 60)
aerobull_add_test(NAME hw_control_loop_test SOURCES control_loop_test.cpp
                  LIBS aerobull::hw LABELS fast TIMEOUT 60)
aerobull_add_test(NAME hw_px4_adapters_test SOURCES px4_adapters_test.cpp
                  LIBS aerobull::hw LABELS fast)
aerobull_add_test(NAME hw_servo_channels_test SOURCES servo_channels_test.cpp
                  LIBS aerobull::hw LABELS fast TIMEOUT 60)
aerobull_add_test(NAME hw_realtime_test SOURCES realtime_test.cpp
                  LIBS aerobull::hw_io LABELS fast TIMEOUT 60)

# Build test: hw/ flies the controller the simulator flies. Both aerobull_hw and aerobull_sim
# must link the one aerobull_controller target directly, and neither may compile controller
# sources of its own (a copy would build and pass its own tests while the vehicle ran other
# code than the simulation validated). Checked at configure time, so a violation stops the
# build, and again by ctest from the link lines as generated.
include(${CMAKE_CURRENT_SOURCE_DIR}/controller_link_check.cmake)
if(TARGET aerobull_sim)
  aerobull_check_controller_link(aerobull_hw aerobull_sim)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/controller_link.cmake CONTENT
"set(AEROBULL_CONTROLLER_FILE \"$<TARGET_FILE:aerobull_controller>\")
set(aerobull_hw_LINK \"$<TARGET_PROPERTY:aerobull_hw,LINK_LIBRARIES>\")
set(aerobull_sim_LINK \"$<TARGET_PROPERTY:aerobull_sim,LINK_LIBRARIES>\")
set(aerobull_hw_SOURCES \"$<TARGET_PROPERTY:aerobull_hw,SOURCES>\")
set(aerobull_sim_SOURCES \"$<TARGET_PROPERTY:aerobull_sim,SOURCES>\")
")
  add_test(NAME hw_links_the_simulators_controller
           COMMAND ${CMAKE_COMMAND} -DFACTS=${CMAKE_CURRENT_BINARY_DIR}/controller_link.cmake
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/controller_link_check.cmake)
  set_tests_properties(hw_links_the_simulators_controller PROPERTIES LABELS fast)
endif()

if(TARGET aerobull_hw_dds)
  add_subdirectory(dds)
endif()
