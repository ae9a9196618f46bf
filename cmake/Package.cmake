# `scripts/package` (cpack -G DEB): aerobull_<version>_<arch>.deb with what `cmake --install`
# puts under /usr (bin/aerobull, share/aerobull/...). `apt install ./aerobull_*.deb` on a fresh
# Debian 12 pulls the runtime dependencies below by package name.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aerobull)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}: MuJoCo 2.2 tilt-rotor aerial manipulator")
set(CPACK_PACKAGE_CONTACT "AEROBULL testbed maintainers <aerobull@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # aerobull_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# One line per library the binary links (readelf -d: NEEDED), mapped to its Debian 12 package
# with dpkg -S, and the programs it starts; the package test (cmake/package_test.cmake) checks
# the list against the packaged binary, so a new library cannot be forgotten here.
set(AEROBULL_DEB_DEPENDS
    "libc6 (>= 2.36)"
    "libstdc++6 (>= 12)"
    "libgcc-s1"
    "libmujoco2.2.2"
    "libosmesa6"
    "libpng16-16"
    "libyaml-cpp0.7"
    "liburdfdom-model3.0"
    "libconsole-bridge1.0"
    "libtinyxml2.6.2v5"
    "libassimp5"
    "libfastrtps2.9"
    "libfastcdr1"
    "libnlopt0"
    "ffmpeg"  # --video (render/src/video_encoder.cpp)
    "gnuplot-nox | gnuplot")  # plots (scenarios/src/gnuplot.cpp)
list(JOIN AEROBULL_DEB_DEPENDS ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "slurm-client")  # aerobull sweep --slurm
include(CPack)

# builds the package into a temporary folder, inspects it, unpacks it (dpkg -x, no install)
# and runs Case 2 from the unpacked tree
add_test(NAME package_deb
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK=${PROJECT_BINARY_DIR}/package_test
                 -DCPACK=${CMAKE_CPACK_COMMAND} -P
                 ${PROJECT_SOURCE_DIR}/cmake/package_test.cmake)
set_tests_properties(package_deb PROPERTIES LABELS "install" TIMEOUT 300)
