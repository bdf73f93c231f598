#include "hairgan/dataset/hairstyle_set.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/scratch_folder.h"
#include "hairgan/io/png.h"
#include "hairgan/io/usc_data.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const std::string& path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path);
  return nlohmann::json::parse(bytes.begin(), bytes.end());
}

HairstyleSetOptions SmallSet(const std::string& output) {
  HairstyleSetOptions o;
  o.count = 2;
  o.seed = 9;
  o.output = output;
  o.strands = 40;
  o.points = 8;
  o.mirror = true;
  o.preview_size = 16;
  o.quiet = true;
  return o;
}

TEST(HairstyleSet, WritesFilesPreviewsAndAManifestThatListsThem) {
  const testing::ScratchFolder dir("hairstyle_set");
  const HairstyleSetSummary s = WriteHairstyleSet(SmallSet(dir / "a"));
  EXPECT_EQ(s.hairstyles, 2);
  EXPECT_EQ(s.files, 4);
  EXPECT_EQ(s.manifest, dir / "a" + "/manifest.json");
  const nlohmann::json m = ReadJson(s.manifest);
  EXPECT_EQ(m["generator"], "hairgan hairstyles");
  EXPECT_EQ(m["seed"], 9);
  EXPECT_EQ(m["count"], 2);
  EXPECT_EQ(m["strands"], 40);
  EXPECT_EQ(m["points"], 8);
  EXPECT_EQ(m["family"], "mix");
  EXPECT_EQ(m["mirror"], true);
  ASSERT_EQ(m["hairstyles"].size(), 4u);
  const char* files[] = {"hairstyle_00000.data", "hairstyle_00000_mirror.data",
                         "hairstyle_00001.data", "hairstyle_00001_mirror.data"};
  for (int i = 0; i < 4; ++i) {
    const nlohmann::json& e = m["hairstyles"][i];
    EXPECT_EQ(e["index"], i / 2);
    EXPECT_EQ(e["file"], files[i]);
    EXPECT_EQ(e["mirrored"], i % 2 == 1);
    EXPECT_TRUE(e["params"].is_object());
    const HairModel hair = ReadUscDataFile(dir / "a" + "/" + files[i]);
    ASSERT_EQ(hair.strands.size(), 40u);
    for (const Strand& strand : hair.strands) EXPECT_EQ(strand.size(), 8u);
    const Image preview = ReadPng(dir / "a" + "/" + e["preview"].get<std::string>());
    EXPECT_EQ(preview.height, 16);
    EXPECT_GE(preview.width, 3 * 16);  // three views side by side
  }
  // The mirror image is x → −x of its original, point by point.
  const HairModel a = ReadUscDataFile(dir / "a/hairstyle_00001.data"),
                  b = ReadUscDataFile(dir / "a/hairstyle_00001_mirror.data");
  EXPECT_FLOAT_EQ(b.strands[3][5].x(), -a.strands[3][5].x());
  EXPECT_FLOAT_EQ(b.strands[3][5].y(), a.strands[3][5].y());
  // The dataset reads the non-mirrored files (its poses mirror them).
  EXPECT_EQ(
      ListHairstyleFiles(dir / "a"),
      (std::vector<std::string>{dir / "a/hairstyle_00000.data", dir / "a/hairstyle_00001.data"}));
}

TEST(HairstyleSet, SameOptionsSameBytesAndALargerCountExtendsASmallerOne) {
  const testing::ScratchFolder dir("hairstyle_set");
  HairstyleSetOptions o = SmallSet(dir / "a");
  o.mirror = false;
  o.preview = false;
  WriteHairstyleSet(o);
  o.output = dir / "b";
  WriteHairstyleSet(o);
  o.output = dir / "c";
  o.count = 3;
  WriteHairstyleSet(o);
  for (const char* f : {"hairstyle_00000.data", "hairstyle_00001.data"}) {
    EXPECT_EQ(ReadFileBytes(dir / "a/" + f), ReadFileBytes(dir / "b/" + f)) << f;
    EXPECT_EQ(ReadFileBytes(dir / "a/" + f), ReadFileBytes(dir / "c/" + f)) << f;
  }
  EXPECT_NE(ReadFileBytes(dir / "a/hairstyle_00000.data"),
            ReadFileBytes(dir / "a/hairstyle_00001.data"));
  EXPECT_FALSE(fs::exists(dir / "a/hairstyle_00000.png"));
  EXPECT_FALSE(ReadJson(dir / "a/manifest.json")["hairstyles"][0].contains("preview"));
}

TEST(HairstyleSet, AnInterruptedRunResumesAndKeepsTheFinishedHairstyles) {
  const testing::ScratchFolder dir("hairstyle_set");
  HairstyleSetOptions o = SmallSet(dir / "a");
  o.count = 3;
  WriteHairstyleSet(o);
  const nlohmann::json whole = ReadJson(dir / "a/manifest.json");
  // An interruption during hairstyle 1: its mirror preview (its last file) and everything after
  // it missing, no manifest; hairstyle 0's data file marked so that a rewrite would show.
  fs::remove(dir / "a/hairstyle_00001_mirror.png");
  for (const char* f : {"hairstyle_00002.data", "hairstyle_00002_mirror.data",
                        "hairstyle_00002.png", "hairstyle_00002_mirror.png", "manifest.json"})
    fs::remove(dir / "a/" + f);
  const std::vector<uint8_t> second = ReadFileBytes(dir / "a/hairstyle_00001.data");
  std::ofstream(dir / "a/hairstyle_00000.data", std::ios::app) << "kept";
  const std::vector<uint8_t> marked = ReadFileBytes(dir / "a/hairstyle_00000.data");
  const HairstyleSetSummary s = WriteHairstyleSet(o);
  EXPECT_EQ(s.hairstyles, 3);
  EXPECT_EQ(s.kept, 1);  // hairstyle 0; 1 and 2 made again
  EXPECT_EQ(s.files, 6);
  EXPECT_EQ(ReadFileBytes(dir / "a/hairstyle_00000.data"), marked);
  EXPECT_EQ(ReadFileBytes(dir / "a/hairstyle_00001.data"), second);
  EXPECT_TRUE(fs::exists(dir / "a/hairstyle_00002_mirror.png"));
  EXPECT_EQ(ReadJson(dir / "a/manifest.json"), whole);
  // The same folder with other options is refused, not mixed.
  o.seed = 10;
  EXPECT_THROW(WriteHairstyleSet(o), InvalidArgument);
  o.seed = 9;
  o.strands = 41;
  EXPECT_THROW(WriteHairstyleSet(o), InvalidArgument);
}

TEST(HairstyleSet, OneFamilyAndTheErrors) {
  const testing::ScratchFolder dir("hairstyle_set");
  HairstyleSetOptions o = SmallSet(dir / "bob");
  o.family = "bob";
  o.mirror = false;
  o.preview = false;
  WriteHairstyleSet(o);
  const nlohmann::json m = ReadJson(dir / "bob/manifest.json");
  EXPECT_EQ(m["family"], "bob");
  for (const nlohmann::json& e : m["hairstyles"]) EXPECT_EQ(e["family"], "bob");
  for (auto bad :
       {+[](HairstyleSetOptions& x) { x.count = 0; }, +[](HairstyleSetOptions& x) { x.points = 1; },
        +[](HairstyleSetOptions& x) { x.output.clear(); },
        +[](HairstyleSetOptions& x) { x.preview_size = 8; },
        +[](HairstyleSetOptions& x) { x.family = "no_such_family"; }}) {
    HairstyleSetOptions b = SmallSet(dir / "x");
    bad(b);
    EXPECT_THROW(WriteHairstyleSet(b), InvalidArgument);
  }
  // A folder without a manifest: its strand files; a broken manifest is named.
  fs::create_directories(dir / "plain");
  fs::copy_file(dir / "bob/hairstyle_00000.data", dir / "plain/z.data");
  EXPECT_EQ(ListHairstyleFiles(dir / "plain"), std::vector<std::string>{dir / "plain/z.data"});
  std::ofstream(dir / "plain/manifest.json") << "{ not json";
  EXPECT_THROW(ListHairstyleFiles(dir / "plain"), FormatError);
  fs::create_directories(dir / "empty");
  EXPECT_THROW(ListHairstyleFiles(dir / "empty"), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
