#include "aerobull/scenarios/sample_spool.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace aerobull::scenarios {
namespace {

// the file holds the samples' bytes as they are in memory: read back by the process that wrote
// them, never by another
static_assert(std::is_trivially_copyable<Sample>::value, "Sample is spooled as raw bytes");

std::string temporaryFolder() {
  const char* dir = std::getenv("TMPDIR");
  return dir != nullptr && *dir != '\0' ? dir : "/tmp";
}

}  // namespace

SampleSpool::~SampleSpool() {
  if (file_ != nullptr) std::fclose(file_);
}

void SampleSpool::append(const Sample& s) {
  // grown by doubling, not reserved: a short run (a sweep point) takes only what it needs, and
  // the doubling lands exactly on the power of two kSamplesInMemory
  memory_.push_back(s);
  if (memory_.size() == kSamplesInMemory) spill();
}

void SampleSpool::spill() {
  const std::string dir = temporaryFolder();
  if (file_ == nullptr) {
    std::string path = dir + "/aerobull-samples-XXXXXX";
    const int fd = ::mkstemp(path.data());
    if (fd < 0) {
      throw std::runtime_error(dir + ": cannot create a temporary file for a phase's samples (" +
                               std::strerror(errno) + "; set TMPDIR to a writable folder)");
    }
    ::unlink(path.c_str());  // nameless from here on: nothing to remove however the run ends
    file_ = ::fdopen(fd, "w+b");
    if (file_ == nullptr) {
      ::close(fd);
      throw std::runtime_error(dir + ": cannot open a temporary file for a phase's samples");
    }
  }
  if (std::fwrite(memory_.data(), sizeof(Sample), memory_.size(), file_) != memory_.size()) {
    throw std::runtime_error(dir + ": cannot write a phase's samples to a temporary file (" +
                             std::strerror(errno) + "; disk full?)");
  }
  spilled_ += memory_.size();
  memory_.clear();
}

void SampleSpool::forEach(const std::function<void(const Sample&)>& visit) {
  if (spilled_ > 0) {
    // read back through a buffer of the in-memory size's 1/64 (256 KB)
    if (std::fflush(file_) != 0 || std::fseek(file_, 0, SEEK_SET) != 0) {
      throw std::runtime_error("cannot read back a phase's samples from their temporary file");
    }
    std::vector<Sample> chunk(kSamplesInMemory / 64);
    std::size_t left = spilled_;
    while (left > 0) {
      const std::size_t want = std::min(left, chunk.size());
      if (std::fread(chunk.data(), sizeof(Sample), want, file_) != want) {
        throw std::runtime_error("cannot read back a phase's samples from their temporary file");
      }
      for (std::size_t i = 0; i < want; ++i) visit(chunk[i]);
      left -= want;
    }
    // further appends go to the end again
    std::fseek(file_, 0, SEEK_END);
  }
  for (const Sample& s : memory_) visit(s);
}

void SampleSpool::clear() {
  memory_.clear();
  if (file_ != nullptr && spilled_ > 0) {
    std::fflush(file_);
    if (::ftruncate(::fileno(file_), 0) != 0 || std::fseek(file_, 0, SEEK_SET) != 0) {
      // a file that cannot be emptied is dropped; the next spill makes a new one
      std::fclose(file_);
      file_ = nullptr;
    }
  }
  spilled_ = 0;
}

}  // namespace aerobull::scenarios
