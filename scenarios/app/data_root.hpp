// Where the installed or the build-tree `aerobull` finds its models and scenarios by default.
#pragma once

#include <string>

namespace aerobull::app {

/// <prefix>/share/aerobull when the executable runs from <prefix>/bin and that folder holds the
/// models (an installed copy, `cmake --install` or the .deb), else the source tree it was built
/// from (AEROBULL_BUILD_SOURCE_DIR, scenarios/CMakeLists.txt).
std::string dataRoot();

}  // namespace aerobull::app
