#include "hairgan/dataset/orient_recipe.h"

#include <gtest/gtest.h>

#include "hairgan/core/errors.h"

namespace hairgan {
namespace {

TEST(OrientRecipe, ComesFromTheDatasetOptionsAndGoesBackOntoAPhotosOptions) {
  OrientOptions made;
  made.quadrature = true;
  made.mask_fill_sigma = 4;
  made.iterations = 7;  // a pair draws its own count in [min, max]
  const OrientRecipe recipe = OrientRecipeOf(made, 1, 2);
  EXPECT_TRUE(recipe.quadrature);
  EXPECT_EQ(recipe.mask_fill_sigma, 4.0);
  EXPECT_EQ(recipe.min_iterations, 1);
  EXPECT_EQ(recipe.max_iterations, 2);

  OrientOptions photo;
  photo.iterations = 3;
  photo.orientations = 48;  // not part of the recipe: kept
  const OrientOptions applied = ApplyOrientRecipe(recipe, photo);
  EXPECT_TRUE(applied.quadrature);
  EXPECT_EQ(applied.mask_fill_sigma, 4.0);
  EXPECT_EQ(applied.iterations, 2);  // clamped into [1, 2]
  EXPECT_EQ(applied.orientations, 48);
  photo.iterations = 1;
  EXPECT_EQ(ApplyOrientRecipe(recipe, photo).iterations, 1);
  // The default recipe is the authors' method: it turns quadrature and the fill off.
  photo.quadrature = true;
  photo.mask_fill_sigma = 2;
  photo.iterations = 9;
  const OrientOptions plain = ApplyOrientRecipe(OrientRecipe(), photo);
  EXPECT_FALSE(plain.quadrature);
  EXPECT_EQ(plain.mask_fill_sigma, 0.0);
  EXPECT_EQ(plain.iterations, 5);
}

TEST(OrientRecipe, JsonRoundTripDefaultsAndErrors) {
  const OrientRecipe recipe = OrientRecipeOf(OrientOptions(), 2, 4);
  EXPECT_EQ(OrientRecipeFromJson(ToJson(recipe), "m.json"), recipe);
  EXPECT_EQ(ToJson(recipe)["min_iterations"], 2);
  EXPECT_EQ(OrientRecipeFromJson(nlohmann::json::object(), "m.json"), OrientRecipe());
  EXPECT_THROW(OrientRecipeFromJson(nlohmann::json::array(), "m.json"), FormatError);
  EXPECT_THROW(OrientRecipeFromJson(nlohmann::json{{"max_iterations", 11}}, "m.json"), FormatError);
  EXPECT_THROW(OrientRecipeFromJson(nlohmann::json{{"mask_fill_sigma", -1}}, "m.json"),
               FormatError);
  try {
    OrientRecipeFromJson(nlohmann::json{{"quadrature", "yes"}}, "model.pt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("model.pt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hairgan
