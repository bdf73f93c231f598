// Wall-clock timing of the stages of a job: the one stopwatch and the one stage-time record of
// hairgan (PhotoResult::timings, Reconstruction::timings and report.json's "timings", the seconds
// of synthesis, training, evaluations).
#pragma once

#include <chrono>
#include <string>

namespace hairgan {

// Wall-clock seconds of one stage, in the order the stages ran.
struct StageTime {
  std::string stage;
  double seconds = 0;
};

// A steady (monotonic) clock started when constructed.
class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}

  // Seconds since the start.
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // Seconds since the start, and starts again: consecutive laps time consecutive stages.
  double Lap() {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return seconds;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace hairgan
