#include "data_root.hpp"

#include <filesystem>
#include <system_error>

namespace aerobull::app {

std::string dataRoot() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share = exe.parent_path().parent_path() / "share" / "aerobull";
    if (fs::is_directory(share / "models", ec) && fs::is_directory(share / "scenarios", ec)) {
      return share.string();
    }
  }
  return AEROBULL_BUILD_SOURCE_DIR;
}

}  // namespace aerobull::app
