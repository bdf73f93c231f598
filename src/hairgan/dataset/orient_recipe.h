// How X's orientation channels were computed, beyond the preset: the orientation recipe of a
// dataset. The dataset builder records it in the manifest ("orient", dataset/samples.h), training
// copies it into the model file's meta ("orient"), and reconstruct computes a photo's maps the same
// way (pipeline/reconstruct.h PhotoOptionsForModel). Its two conversions live here: from the
// options a dataset was made with (OrientRecipeOf) and back onto the options a photo is oriented
// with (ApplyOrientRecipe).
//
// JSON: {"quadrature": false, "mask_fill_sigma": 0, "min_iterations": 3, "max_iterations": 5}.
// Absent from a manifest or a model file = the defaults, the authors' method (datasets made before
// manifests recorded a recipe used it).
//
// OrientOptions is orient/orientation.h's plain struct; only its fields are used here, so this
// file builds without the orient library (and OpenCV) in the training-only build.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hairgan/orient/orientation.h"

namespace hairgan {

struct OrientRecipe {
  bool quadrature = false;       // OrientOptions::quadrature
  double mask_fill_sigma = 0.0;  // OrientOptions::mask_fill_sigma, pixels
  int min_iterations = 3;        // orientation iterations, drawn per sample in [min, max]
  int max_iterations = 5;
  bool operator==(const OrientRecipe& other) const;
};

nlohmann::json ToJson(const OrientRecipe& recipe);
// Missing keys keep their defaults; throws FormatError naming `where` for a wrong type or a value
// out of range (iterations 1 .. 10, min ≤ max; fill sigma in [0, 100]).
OrientRecipe OrientRecipeFromJson(const nlohmann::json& j, const std::string& where);

// The recipe of maps computed with `orient` and iterations drawn in [min_iterations,
// max_iterations] (what dataset/pairs.h PairOptions holds).
OrientRecipe OrientRecipeOf(const OrientOptions& orient, int min_iterations, int max_iterations);

// `options` set to compute maps as `recipe` says: quadrature and mask fill as recorded, the
// iteration count clamped into the recipe's [min, max]; every other field as given.
OrientOptions ApplyOrientRecipe(const OrientRecipe& recipe, OrientOptions options);

}  // namespace hairgan
