#include "core/timer.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace strata {

Progress::Progress(std::string label, std::uint64_t total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { finish(); }

void Progress::update(std::uint64_t done) {
  if (!enabled_ || finished_) return;
  const double now = clock_.seconds();
  if (now - last_draw_ < 0.2 && done < total_) return;
  last_draw_ = now;
  const double rate = now > 0 ? static_cast<double>(done) / now : 0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
  const double percent = total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  fmt::print(stderr, "\r{}: {:5.1f}% ({}/{} {}, {:.3g} {}/s, ETA {:.1f} s)   ", label_, percent, done, total_,
             unit_, rate, unit_, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  update(total_);
  finished_ = true;
  fmt::print(stderr, "\n");
}

}  // namespace strata
