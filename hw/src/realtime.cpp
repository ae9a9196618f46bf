#include "aerobull/hw/realtime.hpp"

#include <pthread.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace aerobull::hw {
namespace {

// under a sanitizer the lock is skipped and said so rather than reported as held (realtime.hpp)
#if defined(__SANITIZE_ADDRESS__)
constexpr const char* kSanitizer = "AddressSanitizer";
#elif defined(__SANITIZE_THREAD__)
constexpr const char* kSanitizer = "ThreadSanitizer";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr const char* kSanitizer = "AddressSanitizer";
#elif __has_feature(thread_sanitizer)
constexpr const char* kSanitizer = "ThreadSanitizer";
#else
constexpr const char* kSanitizer = nullptr;
#endif
#else
constexpr const char* kSanitizer = nullptr;
#endif

void append(std::string& text, const std::string& part) {
  if (!text.empty()) text += "; ";
  text += part;
}

}  // namespace

RealtimeScope::RealtimeScope(const RealtimeParams& params) {
  std::string refused;
  if (params.lock_memory) {
    if (kSanitizer) {
      append(refused, std::string("mlockall skipped under ") + kSanitizer);
    } else if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      status_.memory_locked = true;
    } else {
      append(refused, std::string("mlockall refused (") + std::strerror(errno) + ")");
    }
  }
  if (params.fifo) {
    const pthread_t self = ::pthread_self();
    if (::pthread_getschedparam(self, &old_policy_, &old_param_) == 0) {
      sched_param param{};
      param.sched_priority = params.fifo_priority;
      const int result = ::pthread_setschedparam(self, SCHED_FIFO, &param);
      if (result == 0) {
        status_.fifo = true;
        restore_ = true;
      } else {
        append(refused, "SCHED_FIFO priority " + std::to_string(params.fifo_priority) +
                            " refused (" + std::strerror(result) + ")");
      }
    }
  }
  if (!refused.empty()) {
    status_.warning = "aerobull hw: " + refused + "; running at " +
                      (status_.fifo ? "SCHED_FIFO" : "normal priority") +
                      ", expect more jitter than on the vehicle";
    std::fprintf(stderr, "%s\n", status_.warning.c_str());
  }
}

RealtimeScope::~RealtimeScope() {
  if (restore_) ::pthread_setschedparam(::pthread_self(), old_policy_, &old_param_);
}

}  // namespace aerobull::hw
