# hw/: what runs on the vehicle besides the controller. Two libraries, so the device side can be
# built and tested without the controller:
#   aerobull_hw_io  Dynamixel codecs and buses, serial transport, pseudo-terminals, servo
#                   emulators and drivers, unit maps, PX4 message mirrors, the periodic timer.
#                   POSIX only (and the header-only angle constants, aerobull::angles).
#   aerobull_hw     the control loop around the Controller: state sources, actuator sinks, the
#                   hold-then-disarm guard, the PX4 and servo adapters. Links aerobull::controller,
#                   the one target the simulator links too (checked in test/hw).
find_package(Threads REQUIRED)

add_library(aerobull_hw_io
  src/dynamixel_protocol1.cpp
  src/dynamixel_protocol2.cpp
  src/dynamixel_bus.cpp
  src/serial_transport.cpp
  src/pseudo_terminal.cpp
  src/servo_emulator.cpp
  src/ax12a_emulator.cpp
  src/xl430_emulator.cpp
  src/tilt_servo_map.cpp
  src/plate_servo_map.cpp
  src/px4_motor_map.cpp
  src/device_health.cpp
  src/ax12a_driver.cpp
  src/xl430_driver.cpp
  src/period_statistics.cpp
  src/periodic_timer.cpp
  src/realtime.cpp
)
add_library(aerobull::hw_io ALIAS aerobull_hw_io)
# the XL430 files name their control table (addr) and datasheet defaults as the AX-12A files
# do, each in its own anonymous namespace: they compile on their own, not in a unity batch
set_source_files_properties(src/xl430_emulator.cpp src/xl430_driver.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(aerobull_hw_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# util: openpty (part of libc since glibc 2.34, still a separate library before)
target_link_libraries(aerobull_hw_io PUBLIC aerobull::angles Threads::Threads util
  PRIVATE aerobull_warnings)
target_compile_features(aerobull_hw_io PUBLIC cxx_std_17)

add_library(aerobull_hw
  src/command_guard.cpp
  src/control_loop.cpp
  src/px4_motor_sink.cpp
  src/px4_odometry_source.cpp
  src/servo_channels.cpp
  src/hardware_params.cpp
)
add_library(aerobull::hw ALIAS aerobull_hw)
target_include_directories(aerobull_hw PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(aerobull_hw PUBLIC aerobull::controller aerobull::hw_io
  PRIVATE aerobull_warnings)
target_compile_features(aerobull_hw PUBLIC cxx_std_17)
include(${PROJECT_SOURCE_DIR}/cmake/Dds.cmake)
