# models/ tools: URDF reading, the URDF <-> MJCF check, the importer (urdfdom, assimp, MuJoCo).
if(NOT TARGET aerobull_model_tools)
  return()
endif()

aerobull_add_test(NAME model_tools_test
  SOURCES urdf_check_test.cpp urdf_import_test.cpp malformed_input_test.cpp mjcf_visuals_test.cpp
          ply_check_test.cpp model_test_support.cpp
  LIBS aerobull::model_tools LABELS fast)
target_compile_definitions(model_tools_test PRIVATE
  AEROBULL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AEROBULL_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# the shipped URDF is accepted by urdfdom's own checker (Debian liburdfdom-tools)
find_program(CHECK_URDF check_urdf)
if(CHECK_URDF)
  add_test(NAME models_check_urdf COMMAND ${CHECK_URDF} ${PROJECT_SOURCE_DIR}/models/aerobull.urdf)
  set_tests_properties(models_check_urdf PROPERTIES LABELS fast TIMEOUT 30)
else()
  message(WARNING "check_urdf not found (Debian liburdfdom-tools): test models_check_urdf not added")
endif()

# the committed meshes are what the generator writes
add_test(NAME models_meshes_up_to_date
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meshes_up_to_date.sh
          $<TARGET_FILE:aerobull_generate_meshes> ${PROJECT_SOURCE_DIR}/models/meshes)
set_tests_properties(models_meshes_up_to_date PROPERTIES LABELS fast TIMEOUT 60)

if(TARGET aerobull)
  add_test(NAME models_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/model_cli_test.sh
           $<TARGET_FILE:aerobull> ${PROJECT_SOURCE_DIR})
  set_tests_properties(models_cli PROPERTIES LABELS fast TIMEOUT 120)
  # the committed OBJ copies (models/aerobull.xml draws them) are the conversion of the PLYs
  add_test(NAME models_meshes_obj_up_to_date
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/meshes_obj_up_to_date.sh $<TARGET_FILE:aerobull>
            ${PROJECT_SOURCE_DIR}/models/meshes ${PROJECT_SOURCE_DIR}/models/meshes/obj)
  set_tests_properties(models_meshes_obj_up_to_date PROPERTIES LABELS fast TIMEOUT 60)
endif()
