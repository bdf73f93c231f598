#include "hairgan/core/threads.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hairgan {

namespace {
std::atomic<int> g_threads{0};
}

int HardwareThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void SetThreadCount(int n) { g_threads = n <= 0 ? HardwareThreads() : n; }

int ThreadCount() {
  const int n = g_threads.load();
  return n <= 0 ? HardwareThreads() : n;
}

void ParallelFor(int64_t begin, int64_t end, const std::function<void(int64_t)>& body) {
  const int64_t n = end - begin;
  if (n <= 0) return;
  const int workers = static_cast<int>(std::min<int64_t>(ThreadCount(), n));
  if (workers <= 1) {
    for (int64_t i = begin; i < end; ++i) body(i);
    return;
  }
  std::atomic<int64_t> next{begin};
  std::exception_ptr error;
  std::mutex error_mutex;
  const int64_t chunk = std::max<int64_t>(1, n / (workers * 8));
  auto run = [&]() {
    while (true) {
      const int64_t start = next.fetch_add(chunk);
      if (start >= end) return;
      const int64_t stop = std::min(end, start + chunk);
      try {
        for (int64_t i = start; i < stop; ++i) body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = end;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace hairgan
