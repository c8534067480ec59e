// Wall-clock timing and a terminal progress line for long work.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace strata {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  void restart() { start_ = std::chrono::steady_clock::now(); }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// A progress line on stderr with rate and ETA, redrawn at most a few times a second.
/// Quiet when stderr is not a terminal, so logs and CI output stay clean.
class Progress {
 public:
  Progress(std::string label, std::uint64_t total, std::string unit = "items");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Records that `done` of `total` are finished (thread-compatible: call from one thread).
  void update(std::uint64_t done);
  void finish();

 private:
  std::string label_, unit_;
  std::uint64_t total_;
  bool enabled_;
  bool finished_ = false;
  Stopwatch clock_;
  double last_draw_ = -1;
};

}  // namespace strata
