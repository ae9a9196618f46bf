# Tools that build and check the robot description: the URDF <-> MJCF consistency check and the
# URDF importer (urdfdom, assimp, MuJoCo through aerobull::sim), and the generator of the
# vehicle's source meshes (models/meshes/*.ply).
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)

add_library(aerobull_model_tools
  tools/src/urdf_reader.cpp
  tools/src/urdf_summary.cpp
  tools/src/mjcf_summary.cpp
  tools/src/description_check.cpp
  tools/src/uri_resolver.cpp
  tools/src/mesh_conversion.cpp
  tools/src/ply_check.cpp
  tools/src/mjcf_writer.cpp
  tools/src/urdf_import.cpp
)
add_library(aerobull::model_tools ALIAS aerobull_model_tools)
target_include_directories(aerobull_model_tools PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/tools/include>)
target_link_libraries(aerobull_model_tools
  PUBLIC aerobull::sim urdfdom::urdfdom_model
  PRIVATE assimp::assimp aerobull_warnings aerobull_cold_code)

# Regenerate the committed meshes with
#   cmake --build BUILD --target aerobull_generate_meshes
#   BUILD/models/aerobull_generate_meshes models/meshes
# (test models_meshes_up_to_date fails when the committed files differ from its output).
add_executable(aerobull_generate_meshes
  tools/generator/generate_meshes.cpp
  tools/generator/mesh_builder.cpp
)
target_link_libraries(aerobull_generate_meshes PRIVATE aerobull::angles Eigen3::Eigen aerobull_warnings)
