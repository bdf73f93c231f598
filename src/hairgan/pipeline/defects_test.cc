// The defects of real portraits, measured on the example photo with the shipped model: no bald
// patch inside the hair (eval/hair_defects.h FindScalpHoles) and few strands standing up; and on
// a short-haired man of the development set (opencv-doc, installed by setup), hair at the back.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "hairgan/core/threads.h"
#include "hairgan/pipeline/reconstruct.h"

namespace hairgan {
namespace {

const std::string kAstronaut = std::string(HAIRGAN_EXAMPLES_DIR) + "/astronaut.png";

ReconstructionMetrics MeasureAstronaut(bool crown_cover, double emergence_degrees) {
  ReconstructOptions options;
  options.synthesis.crown.enabled = crown_cover;
  options.synthesis.growth.root_emergence_degrees = emergence_degrees;
  const Reconstruction r = Reconstruct(options, kAstronaut, Bust::Procedural());
  const ReconstructionMetrics m = MeasureReconstruction(r);
  std::printf(
      "astronaut, crown cover %s, emergence %.0f°: largest bare-scalp hole %lld px front, %lld px "
      "back; %lld of %lld upper-head strands rise > 2 cm; silhouette IoU %.3f, precision %.3f, "
      "recall %.3f\n",
      crown_cover ? "on" : "off", emergence_degrees, (long long)m.scalp_holes_front.largest,
      (long long)m.scalp_holes_back.largest, (long long)m.standing.standing,
      (long long)m.standing.upper_head_strands, m.image.silhouette_iou, m.image.precision,
      m.image.recall);
  return m;
}

TEST(Defects, ExamplePhotoHasNoBaldCrownAndFewStandingStrands) {
  SetThreadCount(0);
  const ReconstructionMetrics m = MeasureAstronaut(true, GrowthOptions{}.root_emergence_degrees);
  // Measured at 512 px: front 114 px (the parting line), back 12 px; 9 of 9,406 strands (0.1 %).
  EXPECT_LE(m.scalp_holes_back.largest, 40);
  EXPECT_LE(m.scalp_holes_front.largest, 200);
  EXPECT_LT(m.standing.standing, m.standing.upper_head_strands * 3 / 100);
  EXPECT_GT(m.image.silhouette_iou, 0.83);
}

TEST(Defects, ExamplePhotoHairStaysInsideTheMaskAndFillsIt) {
  // The front view against the mask used: the fit and fill (synth/fit_to_mask.h, fill_mask.h)
  // take the hair out to the mask and over the bare forehead it shows, the trim (trim_to_mask.h)
  // keeps it off what the photo shows as face or background. Measured: precision 0.984, recall
  // 0.944 (the fill is what covers her fringe: on the generator before the one shipped, 0.981 /
  // 0.771 without it against 0.983 / 0.936 with it, docs/synth.md).
  SetThreadCount(0);
  ReconstructOptions options;
  const Reconstruction r = Reconstruct(options, kAstronaut, Bust::Procedural());
  const ReconstructionMetrics m = MeasureReconstruction(r);
  std::printf("astronaut front view against its mask: precision %.3f, recall %.3f, IoU %.3f\n",
              m.image.precision, m.image.recall, m.image.silhouette_iou);
  EXPECT_GE(m.image.precision, 0.95);
  EXPECT_GE(m.image.recall, 0.9);
}

TEST(Defects, ShortHairSeenFromTheFrontHasABack) {
  // 227943776_1.jpg (tests/data/hair_masks): short hair swept back. The shipped model's volume
  // covers the top and front only; the back cover (synth/crown_cover.h) gives the back of the head,
  // which the photo does not show, hair. Measured: 1,555 hidden probes covered (top cover 0.85);
  // 3,951 of 19,427 strands root at the back below the crown (without the back cover 0 of 11,456).
  const std::string photo = "/usr/share/doc/opencv-doc/opencv4/html/227943776_1.jpg";
  ASSERT_TRUE(std::filesystem::exists(photo)) << photo << " missing: bash scripts/setup.sh";
  SetThreadCount(0);
  auto back_share = [&](bool cover_back, CrownCoverStats* stats) {
    ReconstructOptions options;
    options.synthesis.crown.cover_back = cover_back;
    const Reconstruction r = Reconstruct(options, photo, Bust::Procedural());
    *stats = r.scalp_cover;
    // The back of the head below the crown: roots whose direction from the turned head's centre
    // points away from the camera (z < -0.5) and not up (y < 0.3).
    const Eigen::Vector3d centre = r.photo.posed_bust.HeadCenter();
    int back = 0;
    for (const Strand& s : r.hair.strands) {
      const Eigen::Vector3d d = (s.front().cast<double>() - centre).normalized();
      back += d.z() < -0.5 && d.y() < 0.3;
    }
    std::printf(
        "227943776_1, back cover %s: %d of %zu strands root at the back below the crown; top cover "
        "%.2f, %lld hidden probes covered\n",
        cover_back ? "on" : "off", back, r.hair.strands.size(), stats->TopCoveredFraction(),
        (long long)stats->back);
    return double(back) / std::max<size_t>(1, r.hair.strands.size());
  };
  CrownCoverStats on, off;
  const double with = back_share(true, &on), without = back_share(false, &off);
  EXPECT_GT(on.top_covered, on.top / 2);
  EXPECT_GT(on.back, on.probes / 5);
  EXPECT_EQ(off.back, 0);
  EXPECT_GT(with, 0.15);
  EXPECT_LT(without, 0.02);
}

}  // namespace
}  // namespace hairgan
