#include "hairgan/core/progress.h"

#include <unistd.h>

#include <cmath>

namespace hairgan {

std::string FormatDuration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) {
    std::snprintf(buf, sizeof(buf), "%.1fs", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof(buf), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%dh%02dm", static_cast<int>(s) / 3600,
                  (static_cast<int>(s) % 3600) / 60);
  }
  return buf;
}

Progress::Progress(std::string label, int64_t total, bool quiet, std::FILE* out)
    : label_(std::move(label)), total_(total), quiet_(quiet), out_(out) {
  tty_ = out_ != nullptr && ::isatty(::fileno(out_));
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { Finish(); }

double Progress::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::Advance(int64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since >= (tty_ ? 0.1 : plain_interval_s)) {
    last_draw_ = now;
    Draw(false);
  }
}

void Progress::SetStatus(const std::string& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = status;
}

void Progress::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  Draw(true);
}

void Progress::Draw(bool final) {
  if (quiet_ || out_ == nullptr) return;
  const double elapsed = ElapsedSeconds();
  const double rate = elapsed > 0 ? done_ / elapsed : 0;
  std::string eta;
  if (!final && total_ > 0 && rate > 0) eta = " ETA " + FormatDuration((total_ - done_) / rate);
  char counts[96];
  if (total_ > 0) {
    std::snprintf(counts, sizeof(counts), "%lld/%lld", static_cast<long long>(done_),
                  static_cast<long long>(total_));
  } else {
    std::snprintf(counts, sizeof(counts), "%lld", static_cast<long long>(done_));
  }
  char rate_text[48];
  std::snprintf(rate_text, sizeof(rate_text), "%.2f/s", rate);
  std::string line = label_ + " ";
  if (tty_ && total_ > 0) {
    const int width = 24;
    const int filled = static_cast<int>(width * std::min<double>(1.0, double(done_) / total_));
    line += "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
  }
  line += std::string(counts) + " " + rate_text + " " + FormatDuration(elapsed) + eta;
  if (!status_.empty()) line += " " + status_;
  if (tty_) {
    std::fprintf(out_, "\r\033[K%s%s", line.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

}  // namespace hairgan
