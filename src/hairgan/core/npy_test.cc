#include "hairgan/core/npy.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"

namespace hairgan {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("hairgan_npy_test_" + name)).string();
}

TEST(Npy, HeaderIsNumpyCompatible) {
  const std::string path = TempPath("header.npy");
  const float data[6] = {1, 2, 3, 4, 5, 6};
  WriteNpy(path, {2, 3}, data);
  const std::vector<uint8_t> b = ReadFileBytes(path);
  ASSERT_EQ(b.size(), 128u + 24u);  // header padded to a multiple of 64 bytes, then 6 floats
  const std::string header(b.begin() + 10, b.begin() + 128);
  EXPECT_EQ(header.rfind("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", 0), 0u);
  EXPECT_EQ(header.back(), '\n');
  std::remove(path.c_str());
}

TEST(Npy, RoundTripEveryType) {
  const std::string path = TempPath("rt.npy");
  const std::vector<float> f = {0.5f, -1.25f, 3e8f, 0.0f};
  WriteNpy(path, {4}, f.data());
  NpyArray a = ReadNpy(path);
  EXPECT_EQ(a.type, NpyType::kFloat32);
  EXPECT_EQ(a.shape, std::vector<int64_t>({4}));
  EXPECT_EQ(a.ToFloat(), f);
  const std::vector<int8_t> i = {-127, 0, 5, 127, 1, 2};
  WriteNpy(path, {1, 2, 3}, i.data());
  a = ReadNpy(path);
  EXPECT_EQ(a.type, NpyType::kInt8);
  EXPECT_EQ(a.shape, std::vector<int64_t>({1, 2, 3}));
  EXPECT_FLOAT_EQ(a.ToFloat()[0], -127.0f);
  const std::vector<uint8_t> u = {0, 255, 128};
  WriteNpy(path, {3}, u.data());
  a = ReadNpy(path);
  EXPECT_EQ(a.type, NpyType::kUint8);
  EXPECT_FLOAT_EQ(a.ToFloat(1.0f / 255)[1], 1.0f);
  std::remove(path.c_str());
}

TEST(Npy, MalformedFilesAreRefusedWithFileAndOffset) {
  const std::string path = TempPath("bad.npy");
  auto write_bytes = [&](const std::string& s) { std::ofstream(path, std::ios::binary) << s; };
  write_bytes("not an npy file at all");
  try {
    ReadNpy(path);
    FAIL() << "accepted a bad magic";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_EQ(e.offset(), 0);
  }
  // Truncated data: a header for 6 floats followed by 2.
  const float data[6] = {};
  WriteNpy(path, {6}, data);
  std::vector<uint8_t> b = ReadFileBytes(path);
  b.resize(b.size() - 16);
  write_bytes(std::string(b.begin(), b.end()));
  EXPECT_THROW(ReadNpy(path), FormatError);
  EXPECT_THROW(ReadNpy(TempPath("does_not_exist.npy")), IoError);
  std::remove(path.c_str());
}

TEST(ReadFileBytes, AFolderIsAnIoErrorNamingIt) {
  const std::string folder = TempPath("folder");
  std::filesystem::create_directories(folder);
  try {
    ReadFileBytes(folder);
    ADD_FAILURE() << "no error for a folder";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), folder + ": is a folder, not a file");
  }
  EXPECT_THROW(ReadNpy(folder), IoError);
  std::filesystem::remove(folder);
}

TEST(AtomicWrite, FailedWriteLeavesNothing) {
  const std::string path = TempPath("atomic.bin");
  std::remove(path.c_str());
  EXPECT_THROW(AtomicWrite(path,
                           [](std::ostream& out) {
                             out << "partial";
                             throw IoError("simulated failure");
                           }),
               IoError);
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::temp_directory_path())) {
    EXPECT_EQ(e.path().filename().string().rfind("hairgan_npy_test_atomic.bin.tmp", 0),
              std::string::npos);
  }
}

}  // namespace
}  // namespace hairgan
