#include "hairgan/render/contact_sheet.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

TEST(TileImages, PlacesImagesRowByRowWithSeparators) {
  std::vector<Image> images;
  for (int i = 0; i < 5; ++i) images.emplace_back(4, 3, 3, 0.1f * (i + 1));
  ContactSheetOptions o;
  o.columns = 2;
  o.separator_px = 1;
  o.separator_color = {1.0f, 0.0f, 0.5f};
  const Image sheet = TileImages(images, o);
  EXPECT_EQ(sheet.width, 2 * 4 + 1);
  EXPECT_EQ(sheet.height, 3 * 3 + 2);
  EXPECT_EQ(sheet.channels, 3);
  for (int i = 0; i < 5; ++i) {
    const int x0 = (i % 2) * 5, y0 = (i / 2) * 4;
    EXPECT_FLOAT_EQ(sheet.at(x0, y0, 1), 0.1f * (i + 1));
    EXPECT_FLOAT_EQ(sheet.at(x0 + 3, y0 + 2, 2), 0.1f * (i + 1));
  }
  // Separator column and row, and the empty sixth cell, have the separator colour.
  EXPECT_FLOAT_EQ(sheet.at(4, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(sheet.at(4, 0, 2), 0.5f);
  EXPECT_FLOAT_EQ(sheet.at(0, 3, 1), 0.0f);
  EXPECT_FLOAT_EQ(sheet.at(7, 9, 0), 1.0f);
  // Default: one row.
  const Image row = TileImages(images);
  EXPECT_EQ(row.width, 5 * 4 + 4 * 2);
  EXPECT_EQ(row.height, 3);
}

TEST(TileImages, MixedSizesAndErrors) {
  std::vector<Image> images = {Image(2, 2, 1, 0.25f), Image(3, 5, 1, 0.75f)};
  const Image sheet = TileImages(images);
  EXPECT_EQ(sheet.width, 3 + 2 + 3);
  EXPECT_EQ(sheet.height, 5);
  EXPECT_FLOAT_EQ(sheet.at(1, 1), 0.25f);
  EXPECT_FLOAT_EQ(sheet.at(1, 4), 1.0f);  // below the small image: separator fill
  EXPECT_FLOAT_EQ(sheet.at(7, 4), 0.75f);
  EXPECT_THROW(TileImages({}), InvalidArgument);
  EXPECT_THROW(TileImages({Image(2, 2, 1), Image(2, 2, 3)}), InvalidArgument);
  ContactSheetOptions bad;
  bad.separator_px = -1;
  EXPECT_THROW(TileImages(images, bad), InvalidArgument);
}

}  // namespace
}  // namespace hairgan
