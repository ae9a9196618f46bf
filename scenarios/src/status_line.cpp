#include "aerobull/scenarios/status_line.hpp"

#include <cstdio>

namespace aerobull::scenarios {
namespace {
constexpr double kRedrawInterval_s = 0.25;  // live line on a terminal
constexpr double kLogInterval_s = 5.0;      // plain lines into a file or log
}  // namespace

StatusLine::StatusLine(bool enabled, bool live)
    : enabled_(enabled),
      live_(live),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::hours(1)) {}

bool StatusLine::due(bool milestone) const {
  if (!enabled_) return false;
  if (milestone) return true;
  const double since_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_draw_).count();
  return since_s >= (live_ ? kRedrawInterval_s : kLogInterval_s);
}

void StatusLine::draw(const std::string& text) {
  if (!enabled_) return;
  last_draw_ = std::chrono::steady_clock::now();
  if (live_) {
    // the trailing blanks wipe what a longer previous line left
    std::fprintf(stderr, "\r%s   ", text.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
}

void StatusLine::finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

double StatusLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace aerobull::scenarios
