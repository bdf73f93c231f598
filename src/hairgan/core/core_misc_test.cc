#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <set>

#include "hairgan/core/errors.h"
#include "hairgan/core/progress.h"
#include "hairgan/core/random.h"
#include "hairgan/core/threads.h"
#include "hairgan/core/types.h"

namespace hairgan {
namespace {

TEST(Rng, DeterministicAndWellSpread) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.NextU64(), b.NextU64());
  EXPECT_NE(Rng(42).NextU64(), c.NextU64());
  EXPECT_NE(Rng::ForTask(1, 0).NextU64(), Rng::ForTask(1, 1).NextU64());
  Rng r(7);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
  double u = 0;
  for (int i = 0; i < n; ++i) u += r.Uniform();
  EXPECT_NEAR(u / n, 0.5, 0.01);
  // State save/restore continues the same stream, including a cached Normal spare.
  Rng s(11);
  s.Normal();
  const auto state = s.State();
  const double next_normal = s.Normal(), next_uniform = s.Uniform();
  Rng restored(0);
  restored.SetState(state);
  EXPECT_EQ(restored.Normal(), next_normal);
  EXPECT_EQ(restored.Uniform(), next_uniform);
  // Golden value: the generator must not change silently (it would change every dataset).
  EXPECT_EQ(Rng(0).NextU64(), 0x99ec5f36cb75f2b4ULL);
}

TEST(ParallelFor, VisitsEveryIndexOnceAndPropagatesErrors) {
  SetThreadCount(4);
  std::vector<std::atomic<int>> hits(1000);
  ParallelFor(0, 1000, [&](int64_t i) { hits[i]++; });
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
  EXPECT_THROW(ParallelFor(0, 100,
                           [](int64_t i) {
                             if (i == 37) throw InvalidArgument("bad");
                           }),
               InvalidArgument);
  SetThreadCount(0);
  EXPECT_EQ(ThreadCount(), HardwareThreads());
}

TEST(Progress, PlainLinesWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  {
    Progress p("work", 4, false, f);
    p.plain_interval_s = 0;
    p.Advance(2);
    p.Advance(2);
  }
  std::rewind(f);
  char buf[512] = {};
  const size_t n = std::fread(buf, 1, sizeof(buf) - 1, f);
  std::fclose(f);
  const std::string text(buf, n);
  EXPECT_NE(text.find("work 2/4"), std::string::npos) << text;
  EXPECT_NE(text.find("work 4/4"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(FormatDuration(83), "1m23s");
  EXPECT_EQ(FormatDuration(4.24), "4.2s");
}

TEST(Types, StrandLengthAndVolumeIndex) {
  Strand s = {{0, 0, 0}, {3, 4, 0}, {3, 4, 1}};
  EXPECT_NEAR(StrandLength(s), 6.0, 1e-6);
  EXPECT_EQ(StrandLength(Strand{{1, 2, 3}}), 0.0);
  Volume v(3, 2, 3, 4);
  v.at(2, 1, 2, 3) = 1;
  EXPECT_EQ(v.data.back(), 1.0f);  // w fastest, c slowest
  EXPECT_TRUE(v.Occupied(1, 2, 3));
  EXPECT_FALSE(v.Occupied(0, 0, 0));
  const FormatError e("f.data", 12, "truncated");
  EXPECT_STREQ(e.what(), "f.data: byte 12: truncated");
}

}  // namespace
}  // namespace hairgan
