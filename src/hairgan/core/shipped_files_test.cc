#include "hairgan/core/shipped_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace hairgan {
namespace {

namespace fs = std::filesystem;

TEST(ShippedFiles, SearchOrderEnvironmentExecutableSourceInstall) {
  unsetenv("HAIRGAN_TEST_SHIPPED");
  const std::vector<std::string> c = ShippedFileCandidates("models/x.bin", "HAIRGAN_TEST_SHIPPED");
  ASSERT_EQ(c.size(), 3u);  // beside the executable, the source tree, the install prefix
  const fs::path exe = ExecutableFolder();
  ASSERT_FALSE(exe.empty());
  EXPECT_EQ(c[0], (exe.parent_path() / "models/x.bin").lexically_normal().string());
  EXPECT_EQ(c[1], (fs::path(HAIRGAN_SOURCE_DIR) / "models/x.bin").lexically_normal().string());
  EXPECT_EQ(fs::path(c[2]).filename(), "x.bin");
  EXPECT_EQ(fs::path(c[2]).parent_path().parent_path().filename(), "hairgan");  // share/hairgan
  // The environment variable comes first, as given, when set and not empty.
  setenv("HAIRGAN_TEST_SHIPPED", "rel/../mine.bin", 1);
  const std::vector<std::string> with_env =
      ShippedFileCandidates("models/x.bin", "HAIRGAN_TEST_SHIPPED");
  ASSERT_EQ(with_env.size(), 4u);
  EXPECT_EQ(with_env[0], "rel/../mine.bin");
  setenv("HAIRGAN_TEST_SHIPPED", "", 1);
  EXPECT_EQ(ShippedFileCandidates("models/x.bin", "HAIRGAN_TEST_SHIPPED"), c);
  unsetenv("HAIRGAN_TEST_SHIPPED");
  EXPECT_EQ(ShippedFileCandidates("models/x.bin"), c);
  // A file of the source tree is found there.
  EXPECT_EQ(FindShippedFile(ShippedFileCandidates("scripts/setup.sh")),
            (fs::path(HAIRGAN_SOURCE_DIR) / "scripts/setup.sh").lexically_normal().string());
}

TEST(ShippedFiles, FirstRegularFileWins) {
  const fs::path dir = fs::temp_directory_path() / ("hairgan_shipped_" + std::to_string(getpid()));
  fs::create_directories(dir / "a_folder");
  std::ofstream(dir / "b.txt") << "b";
  std::ofstream(dir / "c.txt") << "c";
  const std::string folder = (dir / "a_folder").string(), b = (dir / "b.txt").string(),
                    c = (dir / "c.txt").string(), none = (dir / "none.txt").string();
  EXPECT_EQ(FindShippedFile({none, folder, b, c}), b);  // a folder is not a file
  EXPECT_EQ(FindShippedFile({c, b}), c);
  EXPECT_EQ(FindShippedFile({none, folder}), "");
  EXPECT_EQ(FindShippedFile({}), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hairgan
