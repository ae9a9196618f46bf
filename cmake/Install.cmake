# `cmake --install`: bin/aerobull and, under share/aerobull/, what it reads by default (models
# with scenes and meshes, scenarios with sweep grids and golden files), laid out as in the source
# tree so the installed binary finds them without flags (scenarios/app/data_root.cpp).
install(TARGETS aerobull RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION share/aerobull/models
        FILES_MATCHING PATTERN "*.xml" PATTERN "*.urdf" PATTERN "*.ply" PATTERN "*.obj"
        PATTERN "*.stl" PATTERN "*.md" PATTERN "tools" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION share/aerobull/scenarios
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.json" PATTERN "*.md" PATTERN "*.csv"
        PATTERN "app" EXCLUDE PATTERN "src" EXCLUDE PATTERN "include" EXCLUDE)

# installs into a temporary prefix and runs Case 2 from there, with no source tree in reach of
# the defaults (the test's working folder is the prefix)
add_test(NAME install_into_temp_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${PROJECT_BINARY_DIR}/install_test -P
                 ${PROJECT_SOURCE_DIR}/cmake/install_test.cmake)
set_tests_properties(install_into_temp_prefix PROPERTIES LABELS "install" TIMEOUT 300)
include(${CMAKE_CURRENT_LIST_DIR}/Package.cmake)
