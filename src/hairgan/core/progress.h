// Progress reporting for long work.
//
// On a terminal (stderr is a TTY) a live bar with count, rate and ETA is redrawn at most 10 times a
// second; otherwise (logs, CI) a plain line is printed every `plain_interval_s` seconds and at the
// end. Thread-safe: Advance may be called from worker threads.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace hairgan {

class Progress {
 public:
  // `total` ≤ 0 means unknown (no ETA). `out` defaults to stderr; `quiet` prints nothing.
  Progress(std::string label, int64_t total, bool quiet = false, std::FILE* out = stderr);
  ~Progress();  // calls Finish() if not done yet
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void Advance(int64_t n = 1);
  // Free text shown after the bar (e.g. current losses).
  void SetStatus(const std::string& status);
  // Prints the final line. Idempotent.
  void Finish();

  int64_t done() const { return done_; }
  double ElapsedSeconds() const;
  double plain_interval_s = 10.0;

 private:
  void Draw(bool final);

  std::string label_;
  std::string status_;
  int64_t total_;
  int64_t done_ = 0;
  bool quiet_;
  bool tty_;
  bool finished_ = false;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

// "1m23s", "4.2s", "2h05m".
std::string FormatDuration(double seconds);

}  // namespace hairgan
