#include "staged_output.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>

namespace aerobull::app {
namespace {

namespace fs = std::filesystem;

// "out/case1/" and "out/case1" are the same folder; "." is the current one
fs::path normalFolder(const std::string& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  return p.filename().empty() ? p.parent_path() : p;
}

// a stage whose process has gone was left by a SIGKILL: nobody else will remove it
void removeAbandonedStages(const fs::path& parent, const std::string& name) {
  const std::string prefix = "." + name + ".partial-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string file = e.path().filename().string();
    if (file.size() <= prefix.size() || file.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid = file.substr(prefix.size());
    if (pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) {
      fs::remove_all(e.path(), ec);
    }
  }
}

}  // namespace

StagedOutput::StagedOutput(const std::string& out_dir) : out_(out_dir) {
  const fs::path out = normalFolder(out_dir);
  const fs::path parent = out.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  removeAbandonedStages(parent, out.filename().string());
  const fs::path stage = parent / ("." + out.filename().string() + ".partial-" +
                                   std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(stage, ec);
  if (!fs::create_directory(stage, ec) || access(parent.c_str(), W_OK) != 0) {
    throw std::runtime_error(out_dir + ": cannot create or write the output folder");
  }
  stage_ = stage.string();
}

StagedOutput::~StagedOutput() {
  std::error_code ignore;
  if (!published_ && !kept_) fs::remove_all(stage_, ignore);
}

void StagedOutput::publish() {
  const fs::path out = normalFolder(out_);
  std::error_code ec;
  // rename(2) replaces an empty folder: the whole set appears at once
  if (!fs::exists(out, ec) || fs::is_empty(out, ec)) {
    fs::rename(stage_, out, ec);
    if (!ec) {
      published_ = true;
      return;
    }
  }
  fs::create_directories(out, ec);
  for (const auto& e : fs::directory_iterator(stage_)) {
    fs::rename(e.path(), out / e.path().filename(), ec);
    if (ec) {
      throw std::runtime_error((out / e.path().filename()).string() +
                               ": cannot move into place: " + ec.message());
    }
  }
  fs::remove(stage_, ec);
  published_ = true;
}

}  // namespace aerobull::app
