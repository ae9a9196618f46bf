// A DDS domain id that no other test process on this machine holds, so that parallel tests
// (ctest -j) never meet, even when their PIDs map to the same id: each id is reserved with an
// exclusive flock on /tmp/aerobull-dds-domain-<id>.lock, held until the process exits (the
// kernel releases it on any exit, SIGKILL included). The search starts from a PID-derived id,
// within 1..232 (0, ROS 2's default, is left to any ROS 2 node on the machine; 232 is the
// largest id whose RTPS ports fit in 16 bits). The child processes a test starts get the id as
// an argument; the lock's descriptor is close-on-exec.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace aerobull::test {

inline constexpr int kTestDomainIds = 232;

/// Reserves the first free id from the one `start` maps to; the lock's descriptor stays open
/// for the rest of the process (that is the reservation). Two calls reserve two ids: flock
/// locks belong to open file descriptions, not to processes.
inline int reserveDomainId(unsigned start) {
  for (int k = 0; k < kTestDomainIds; ++k) {
    const int id = 1 + static_cast<int>((start + static_cast<unsigned>(k)) % kTestDomainIds);
    const std::string path = "/tmp/aerobull-dds-domain-" + std::to_string(id) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return id;
    ::close(fd);
  }
  throw std::runtime_error("reserveDomainId: all 232 test DDS domain ids are taken");
}

/// This process's reserved domain id (the same on every call).
inline int privateDomainId() {
  static const int reserved = reserveDomainId(static_cast<unsigned>(::getpid()));
  return reserved;
}

}  // namespace aerobull::test
