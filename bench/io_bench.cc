// Strand file speed and size: a 10,000-strand × 100-point model (1,000,000 points) written and read
// in each format. Run: build/bench/hairgan_io_bench (or with --benchmark_repetitions=5).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "hairgan/core/file_util.h"
#include "hairgan/core/random.h"
#include "hairgan/io/strand_io.h"

namespace hairgan {
namespace {

const HairModel& BenchModel() {
  static const HairModel model = [] {
    Rng rng(2024);
    HairModel m;
    m.strands.resize(10000);
    for (Strand& s : m.strands) {
      Eigen::Vector3f p(static_cast<float>(rng.Uniform(-0.1, 0.1)),
                        static_cast<float>(rng.Uniform(1.7, 1.9)),
                        static_cast<float>(rng.Uniform(-0.1, 0.1)));
      for (int i = 0; i < 100; ++i) {
        s.push_back(p);
        p += Eigen::Vector3f(static_cast<float>(rng.Normal(0, 0.002)), -0.003f,
                             static_cast<float>(rng.Normal(0, 0.002)));
      }
    }
    return m;
  }();
  return model;
}

std::string BenchPath(const std::string& ext) {
  return (std::filesystem::temp_directory_path() / ("hairgan_io_bench" + ext)).string();
}

void BM_Write(benchmark::State& state, std::string ext, bool ascii_ply) {
  const std::string path = BenchPath(ext);
  StrandWriteOptions options;
  options.ply.binary = !ascii_ply;
  for (auto _ : state) WriteHairModel(path, BenchModel(), options);
  const double bytes = static_cast<double>(std::filesystem::file_size(path));
  state.counters["MB"] = bytes / 1e6;
  state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
}

void BM_Read(benchmark::State& state, std::string ext) {
  const std::string path = BenchPath(ext);
  WriteHairModel(path, BenchModel());
  for (auto _ : state) benchmark::DoNotOptimize(ReadHairModel(path));
  const double bytes = static_cast<double>(std::filesystem::file_size(path));
  state.counters["MB"] = bytes / 1e6;
  state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
}

// Baseline: the file system alone, 12 MB (the size of the .data file) written atomically / read
// back.
void BM_RawBytes(benchmark::State& state, bool write) {
  const std::string path = BenchPath(".raw");
  const std::vector<uint8_t> bytes(12040004, 7);
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  });
  for (auto _ : state) {
    if (write) {
      AtomicWrite(path, [&](std::ostream& out) {
        out.write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      });
    } else {
      benchmark::DoNotOptimize(ReadFileBytes(path));
    }
  }
  state.counters["MB"] = bytes.size() / 1e6;
  state.SetBytesProcessed(static_cast<int64_t>(bytes.size()) * state.iterations());
}

BENCHMARK_CAPTURE(BM_RawBytes, write_baseline, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RawBytes, read_baseline, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, data, std::string(".data"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, hair, std::string(".hair"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, usda, std::string(".usda"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, ply_binary, std::string(".ply"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, ply_ascii, std::string(".ply"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, obj, std::string(".obj"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Read, data, std::string(".data"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Read, hair, std::string(".hair"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hairgan

BENCHMARK_MAIN();
