#include "hairgan/eval/hair_defects.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

// A 40 × 40 view: the bust fills rows 10..39, columns 5..34; hair covers rows 8..25 of columns
// 3..36 except a bare 4 × 3 patch at rows 12..14, columns 18..21; the face below the hair (rows
// 26..39) is bare.
void DrawView(Image* hair, Image* bust) {
  *hair = Image(40, 40, 1, 0.0f);
  *bust = Image(40, 40, 1, 0.0f);
  for (int v = 10; v < 40; ++v)
    for (int u = 5; u < 35; ++u) bust->at(u, v) = 1.0f;
  for (int v = 8; v < 26; ++v)
    for (int u = 3; u < 37; ++u) hair->at(u, v) = 1.0f;
  for (int v = 12; v < 15; ++v)
    for (int u = 18; u < 22; ++u) hair->at(u, v) = 0.0f;
}

TEST(ScalpHoles, BarePatchInsideTheHairCountsAndTheFaceDoesNot) {
  Image hair, bust;
  DrawView(&hair, &bust);
  ScalpHoles holes = FindScalpHoles(hair, bust);
  EXPECT_EQ(holes.count, 1);
  EXPECT_EQ(holes.largest, 12);
  EXPECT_EQ(holes.total, 12);
  // A second patch of 2 pixels.
  hair.at(8, 20) = hair.at(9, 20) = 0.0f;
  holes = FindScalpHoles(hair, bust);
  EXPECT_EQ(holes.count, 2);
  EXPECT_EQ(holes.largest, 12);
  EXPECT_EQ(holes.total, 14);
  // Rows above 13 only: two rows of the 4-wide patch.
  EXPECT_EQ(FindScalpHoles(hair, bust, 14).total, 8);
  // Where the background shows through the hair it is no scalp.
  for (int v = 12; v < 15; ++v)
    for (int u = 18; u < 22; ++u) bust.at(u, v) = 0.0f;
  EXPECT_EQ(FindScalpHoles(hair, bust).largest, 2);
  // Full hair: none.
  DrawView(&hair, &bust);
  for (int v = 12; v < 15; ++v)
    for (int u = 18; u < 22; ++u) hair.at(u, v) = 1.0f;
  EXPECT_EQ(FindScalpHoles(hair, bust).count, 0);
}

TEST(ScalpHoles, BaldTopOpenToTheBackgroundIsNotInsideTheHair) {
  // Hair on the sides only (a bald crown whose bare scalp reaches the silhouette's top edge):
  // nothing above it in its columns, so not a hole of the hair (the hull test is per column too).
  Image hair(40, 40, 1, 0.0f), bust(40, 40, 1, 0.0f);
  for (int v = 10; v < 40; ++v)
    for (int u = 5; u < 35; ++u) bust.at(u, v) = 1.0f;
  for (int v = 14; v < 30; ++v)
    for (int u : {5, 6, 7, 32, 33, 34}) hair.at(u, v) = 1.0f;
  EXPECT_EQ(FindScalpHoles(hair, bust).count, 0);
  EXPECT_THROW(FindScalpHoles(hair, Image(40, 39, 1)), InvalidArgument);
}

TEST(StandingStrands, RiseAboveTheRootOnTheUpperHead) {
  HairModel hair;
  hair.strands.push_back({{0, 1.85f, 0}, {0, 1.86f, -0.01f}, {0, 1.80f, -0.05f}});  // lies down
  hair.strands.push_back({{0, 1.85f, 0}, {0, 1.88f, 0}, {0, 1.90f, 0}});  // stands up 5 cm
  hair.strands.push_back({{0, 1.70f, 0}, {0, 1.75f, 0}});                 // low root: not counted
  hair.strands.push_back({{0, 1.86f, 0}});                                // one point: not a strand
  const StandingStrands s = CountStandingStrands(hair, 1.78);
  EXPECT_EQ(s.upper_head_strands, 2);
  EXPECT_EQ(s.standing, 1);
  EXPECT_EQ(CountStandingStrands(hair, 1.78, 0.06).standing, 0);
  EXPECT_EQ(CountStandingStrands(hair, 1.60).upper_head_strands, 3);
  EXPECT_EQ(CountStandingStrands(hair, 1.60).standing, 2);
}

}  // namespace
}  // namespace hairgan
