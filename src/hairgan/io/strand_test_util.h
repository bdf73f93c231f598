// Test helpers shared by the io tests: seeded hair models and temporary paths.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hairgan/core/random.h"
#include "hairgan/core/types.h"

namespace hairgan::testing_util {

// A model of `strands` random-walk strands rooted on a band around the scalp (y ≈ 1.7–1.9 m).
// Point counts: 1 ("no hair") for about one strand in eight, otherwise uniform in [2, max_points];
// with `uniform_points` > 0 every strand has exactly that many.
inline HairModel MakeTestModel(uint64_t seed, int strands, int max_points, int uniform_points = 0) {
  Rng rng(seed);
  HairModel model;
  model.strands.resize(strands);
  for (Strand& s : model.strands) {
    int m = uniform_points;
    if (m == 0) m = rng.Bernoulli(0.125) ? 1 : 2 + rng.UniformInt(max_points - 1);
    Eigen::Vector3f p(static_cast<float>(rng.Uniform(-0.1, 0.1)),
                      static_cast<float>(rng.Uniform(1.7, 1.9)),
                      static_cast<float>(rng.Uniform(-0.1, 0.1)));
    for (int i = 0; i < m; ++i) {
      s.push_back(p);
      p += Eigen::Vector3f(static_cast<float>(rng.Normal(0, 0.002)),
                           static_cast<float>(-0.004 + rng.Normal(0, 0.001)),
                           static_cast<float>(rng.Normal(0, 0.002)));
    }
  }
  return model;
}

// Bitwise equality of two models (same strands, same float values).
inline ::testing::AssertionResult SameModel(const HairModel& a, const HairModel& b) {
  if (a.strands.size() != b.strands.size()) {
    return ::testing::AssertionFailure()
           << "strand counts " << a.strands.size() << " vs " << b.strands.size();
  }
  for (size_t s = 0; s < a.strands.size(); ++s) {
    if (a.strands[s].size() != b.strands[s].size()) {
      return ::testing::AssertionFailure() << "strand " << s << ": " << a.strands[s].size()
                                           << " vs " << b.strands[s].size() << " points";
    }
    for (size_t i = 0; i < a.strands[s].size(); ++i) {
      if (a.strands[s][i] != b.strands[s][i]) {
        return ::testing::AssertionFailure() << "strand " << s << " point " << i << " differs";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// A fresh path in a per-test temporary folder (removed by the TempDir destructor).
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("hairgan_io_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // Names of the files in the folder.
  std::vector<std::string> Files() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    return names;
  }

 private:
  std::filesystem::path dir_;
};

inline std::vector<uint8_t> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
}

inline void WriteAll(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace hairgan::testing_util
