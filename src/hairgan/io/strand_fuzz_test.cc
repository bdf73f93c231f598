// Bounded random-mutation fuzzing of the binary strand readers. Every mutated file must either
// parse cleanly — and then re-serialise to exactly the same bytes — or raise FormatError naming the
// file; anything else (another exception, a crash, an ASan report) is a failure. Build with
// -DHAIRGAN_SANITIZE=ON to run these under AddressSanitizer and UBSan.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>

#include "hairgan/core/errors.h"
#include "hairgan/core/random.h"
#include "hairgan/io/cyhair.h"
#include "hairgan/io/strand_test_util.h"
#include "hairgan/io/usc_data.h"

namespace hairgan {
namespace {

using testing_util::MakeTestModel;

constexpr int kMutationsPerSeedFile = 2000;

// One random mutation: bit flips, truncation, extension, an overwritten 16/32-bit field (often at
// the offset of a count), a NaN/Inf float, or a deleted / inserted run of bytes.
std::vector<uint8_t> Mutate(const std::vector<uint8_t>& original,
                            const std::vector<size_t>& count_offsets, Rng& rng) {
  std::vector<uint8_t> b = original;
  const int kind = rng.UniformInt(8);
  const auto any_offset = [&](size_t width) -> size_t {
    return b.size() > width
               ? static_cast<size_t>(rng.UniformInt(static_cast<int>(b.size() - width + 1)))
               : 0;
  };
  const uint32_t interesting[] = {0u,
                                  1u,
                                  2u,
                                  3u,
                                  0x7fffffffu,
                                  0x80000000u,
                                  0xffffffffu,
                                  0xfffeu,
                                  0xffffu,
                                  0x10000u,
                                  static_cast<uint32_t>(rng.NextU64())};
  switch (kind) {
    case 0: {  // flip 1–4 random bits
      const int flips = 1 + rng.UniformInt(4);
      for (int i = 0; i < flips && !b.empty(); ++i)
        b[any_offset(1)] ^= static_cast<uint8_t>(1u << rng.UniformInt(8));
      break;
    }
    case 1:  // truncate
      b.resize(b.empty() ? 0 : static_cast<size_t>(rng.UniformInt(static_cast<int>(b.size()))));
      break;
    case 2: {  // append junk
      const int extra = 1 + rng.UniformInt(16);
      for (int i = 0; i < extra; ++i) b.push_back(static_cast<uint8_t>(rng.UniformInt(256)));
      break;
    }
    case 3:
    case 4: {  // overwrite a count field (or any 32-bit field) with an interesting value
      size_t at = (kind == 3 && !count_offsets.empty())
                      ? count_offsets[static_cast<size_t>(
                            rng.UniformInt(static_cast<int>(count_offsets.size())))]
                      : any_offset(4);
      const uint32_t v = interesting[rng.UniformInt(11)];
      if (at + 4 <= b.size()) std::memcpy(b.data() + at, &v, 4);
      break;
    }
    case 5: {  // overwrite a 16-bit field (segments arrays)
      const uint16_t v = static_cast<uint16_t>(interesting[rng.UniformInt(11)]);
      const size_t at = any_offset(2);
      if (at + 2 <= b.size()) std::memcpy(b.data() + at, &v, 2);
      break;
    }
    case 6: {  // a non-finite float somewhere
      const float v = rng.Bernoulli(0.5) ? std::numeric_limits<float>::quiet_NaN()
                                         : std::numeric_limits<float>::infinity();
      const size_t at = any_offset(4);
      if (at + 4 <= b.size()) std::memcpy(b.data() + at, &v, 4);
      break;
    }
    default: {  // delete or insert a run of bytes
      const size_t at = any_offset(0);
      const size_t len = 1 + static_cast<size_t>(rng.UniformInt(8));
      if (rng.Bernoulli(0.5)) {
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                b.begin() + static_cast<std::ptrdiff_t>(std::min(b.size(), at + len)));
      } else {
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), len,
                 static_cast<uint8_t>(rng.UniformInt(256)));
      }
    }
  }
  return b;
}

struct FuzzTally {
  int parsed = 0, refused = 0;
};

// Runs the mutations through `parse_and_reserialize`, which returns the re-serialised bytes.
FuzzTally Fuzz(
    const std::vector<uint8_t>& seed_file, const std::vector<size_t>& count_offsets, uint64_t seed,
    const std::string& path,
    const std::function<std::vector<uint8_t>(const std::vector<uint8_t>&)>& parse_and_reserialize) {
  Rng rng(seed);
  FuzzTally tally;
  for (int i = 0; i < kMutationsPerSeedFile; ++i) {
    const std::vector<uint8_t> bytes = Mutate(seed_file, count_offsets, rng);
    try {
      const std::vector<uint8_t> again = parse_and_reserialize(bytes);
      ++tally.parsed;
      EXPECT_EQ(again, bytes) << "mutation " << i << ": accepted but not re-written byte for byte";
    } catch (const FormatError& e) {
      ++tally.refused;
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_GE(e.offset(), 0) << e.what();
      EXPECT_LE(e.offset(), static_cast<int64_t>(bytes.size())) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutation " << i << ": unexpected exception " << e.what();
    }
  }
  std::printf("  %s: %d mutations parsed cleanly, %d refused with FormatError\n", path.c_str(),
              tally.parsed, tally.refused);
  return tally;
}

TEST(StrandFuzz, UscDataReader) {
  const HairModel model = MakeTestModel(31, 12, 8);
  const std::vector<uint8_t> file = SerializeUscData(model);
  std::vector<size_t> counts = {0};
  size_t at = 4;
  for (const Strand& s : model.strands) {
    counts.push_back(at);
    at += 4 + 12 * s.size();
  }
  const FuzzTally t = Fuzz(file, counts, 1001, "fuzz.data", [](const std::vector<uint8_t>& b) {
    return SerializeUscData(ParseUscData(b, "fuzz.data"));
  });
  EXPECT_EQ(t.parsed + t.refused, kMutationsPerSeedFile);
  EXPECT_GT(t.refused, kMutationsPerSeedFile / 4);  // the mutations do reach the error paths
  EXPECT_GT(t.parsed, 20);  // and some (e.g. changed coordinates) stay valid
}

void FuzzHair(const HairFileContents& contents, uint64_t seed) {
  const std::vector<uint8_t> file = SerializeHairFile(contents);
  std::vector<size_t> counts = {4, 8, 12, 16};
  if (contents.variant == HairFileVariant::kLabHeaderless) counts = {0, 4};
  const FuzzTally t = Fuzz(file, counts, seed, "fuzz.hair", [](const std::vector<uint8_t>& b) {
    const HairFileContents c = ParseHairFile(b, "fuzz.hair");
    HairModelFromHairFile(c);  // must not fail on anything the parser accepted
    return SerializeHairFile(c);
  });
  EXPECT_EQ(t.parsed + t.refused, kMutationsPerSeedFile);
  EXPECT_GT(t.refused, kMutationsPerSeedFile / 4);
  EXPECT_GT(t.parsed, 20);
}

TEST(StrandFuzz, CyHairReaderWithSegments) {
  FuzzHair(MakeHairFileContents(MakeTestModel(32, 12, 8)), 1002);
}

TEST(StrandFuzz, CyHairReaderDefaultSegments) {
  FuzzHair(MakeHairFileContents(MakeTestModel(33, 10, 0, 6)), 1003);
}

TEST(StrandFuzz, CyHairReaderOptionalArrays) {
  HairFileContents c = MakeHairFileContents(MakeTestModel(34, 8, 6));
  c.flags |= kHairHasThickness | kHairHasTransparency | kHairHasColors;
  c.thickness.assign(c.PointCount(), 0.01f);
  c.transparency.assign(c.PointCount(), 0.2f);
  c.colors.assign(3 * c.PointCount(), 0.5f);
  FuzzHair(c, 1004);
}

TEST(StrandFuzz, LabVariants) {
  HairFileContents lower = MakeHairFileContents(MakeTestModel(35, 10, 7));
  lower.variant = HairFileVariant::kLabLowerCase;
  FuzzHair(lower, 1005);
  HairFileContents headerless = MakeHairFileContents(MakeTestModel(36, 10, 7));
  headerless.variant = HairFileVariant::kLabHeaderless;
  headerless.flags = kHairHasSegments | kHairHasPoints;
  FuzzHair(headerless, 1006);
}

}  // namespace
}  // namespace hairgan
