# The MuJoCo plant: model loading, actuator and estimator models, contact sensing, stepping.
find_package(mujoco REQUIRED)
# Debian's libmujoco-dev 2.2.2 exports /usr/include/libqhull_r/ as an include directory of
# mujoco::mujoco without depending on libqhull-dev, and CMake rejects an imported target with a
# missing include path. MuJoCo's public headers do not include qhull: keep only the paths that
# exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing_includes)
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS "${_dir}")
    list(APPEND _mujoco_existing_includes "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing_includes}")

# The plant's plain option types (sim/wall_pose.hpp, sim/model_options.hpp: no MuJoCo), for the
# scenario schema, which holds them without linking the simulator.
add_library(aerobull_plant_options INTERFACE)
add_library(aerobull::plant_options ALIAS aerobull_plant_options)
target_include_directories(aerobull_plant_options INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

add_library(aerobull_sim
  src/mujoco_error.cpp
  src/model_loader.cpp
  src/motor_model.cpp
  src/servo_model.cpp
  src/estimator_model.cpp
  src/contact_sensor.cpp
  src/geometry_offsets.cpp
  src/tilt_drive_model.cpp
  src/stick_slip_friction.cpp
  src/rotor_thrust_losses.cpp
  src/battery_model.cpp
  src/apply_model_options.cpp
  src/plant.cpp
  src/plant_snapshot.cpp
)
add_library(aerobull::sim ALIAS aerobull_sim)
target_include_directories(aerobull_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(aerobull_sim PUBLIC aerobull::controller mujoco::mujoco
                      PRIVATE aerobull_warnings)
target_compile_features(aerobull_sim PUBLIC cxx_std_17)
# Where the shipped models live (sim::shippedModelsDir()), for tools and tests that want the
# default scene without knowing the checkout's path.
target_compile_definitions(aerobull_sim PRIVATE
  AEROBULL_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
