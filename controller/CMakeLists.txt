# The flight controller: Eigen only. The same target is linked by sim/ and hw/.

# The angle constants (aerobull/controller/angles.hpp) alone, header-only and without Eigen:
# the device side of hw/ (aerobull_hw_io) converts degrees too but must not link the controller.
add_library(aerobull_angles INTERFACE)
add_library(aerobull::angles ALIAS aerobull_angles)
target_include_directories(aerobull_angles INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

add_library(aerobull_controller
  src/frames.cpp
  src/vehicle_model.cpp
  src/attitude_controller.cpp
  src/impedance_controller.cpp
  src/desired_attitude.cpp
  src/allocation.cpp
  src/controller.cpp
)
add_library(aerobull::controller ALIAS aerobull_controller)
target_include_directories(aerobull_controller PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(aerobull_controller PUBLIC aerobull::angles Eigen3::Eigen PRIVATE aerobull_warnings)
target_compile_features(aerobull_controller PUBLIC cxx_std_17)

if(AEROBULL_CONTROLLER_ONLY)
  # Shadow every other dependency's headers with ones that #error (cmake/poison): an include of
  # MuJoCo, yaml-cpp, nlohmann or GL anywhere in controller/ or its tests fails the build.
  target_include_directories(aerobull_controller BEFORE PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cmake/poison>)
endif()
