// libFuzzer target for the binary strand readers (optional; clang only):
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DHAIRGAN_LIBFUZZER=ON \
//         -DHAIRGAN_WITH_TORCH=OFF -DHAIRGAN_BUILD_TESTS=OFF && ninja -C build-fuzz
//         hairgan_strand_fuzzer
//   build-fuzz/src/hairgan/io/hairgan_strand_fuzzer -max_total_time=60
// The first input byte picks the reader (.data or .hair); the rest is the file. Anything accepted
// must re-serialise to the same bytes; FormatError is the only allowed failure.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "hairgan/core/errors.h"
#include "hairgan/io/cyhair.h"
#include "hairgan/io/usc_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::vector<uint8_t> bytes(data + 1, data + size);
  try {
    if (data[0] & 1) {
      const hairgan::HairFileContents c = hairgan::ParseHairFile(bytes, "fuzz.hair");
      hairgan::HairModelFromHairFile(c);
      if (hairgan::SerializeHairFile(c) != bytes) std::abort();
    } else {
      if (hairgan::SerializeUscData(hairgan::ParseUscData(bytes, "fuzz.data")) != bytes)
        std::abort();
    }
  } catch (const hairgan::FormatError&) {
  }
  return 0;
}
