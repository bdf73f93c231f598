#include "hairgan/dataset/orient_recipe.h"

#include <algorithm>

#include "hairgan/core/errors.h"

namespace hairgan {

namespace {

template <typename T>
T Value(const nlohmann::json& j, const std::string& key, const std::string& where) {
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(where, -1, "field '" + key + "' has the wrong type: " + e.what());
  }
}

}  // namespace

bool OrientRecipe::operator==(const OrientRecipe& o) const {
  return quadrature == o.quadrature && mask_fill_sigma == o.mask_fill_sigma &&
         min_iterations == o.min_iterations && max_iterations == o.max_iterations;
}

nlohmann::json ToJson(const OrientRecipe& r) {
  return {{"quadrature", r.quadrature},
          {"mask_fill_sigma", r.mask_fill_sigma},
          {"min_iterations", r.min_iterations},
          {"max_iterations", r.max_iterations}};
}

OrientRecipe OrientRecipeFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw FormatError(where, -1, "field 'orient' must be an object");
  OrientRecipe r;
  if (j.contains("quadrature")) r.quadrature = Value<bool>(j, "quadrature", where);
  if (j.contains("mask_fill_sigma")) r.mask_fill_sigma = Value<double>(j, "mask_fill_sigma", where);
  if (j.contains("min_iterations")) r.min_iterations = Value<int>(j, "min_iterations", where);
  if (j.contains("max_iterations")) r.max_iterations = Value<int>(j, "max_iterations", where);
  if (r.min_iterations < 1 || r.max_iterations > 10 || r.min_iterations > r.max_iterations) {
    throw FormatError(where, -1, "orient: iterations must satisfy 1 <= min <= max <= 10");
  }
  if (!(r.mask_fill_sigma >= 0 && r.mask_fill_sigma <= 100)) {
    throw FormatError(where, -1, "orient: mask_fill_sigma must lie in [0, 100]");
  }
  return r;
}

OrientRecipe OrientRecipeOf(const OrientOptions& orient, int min_iterations, int max_iterations) {
  OrientRecipe r;
  r.quadrature = orient.quadrature;
  r.mask_fill_sigma = orient.mask_fill_sigma;
  r.min_iterations = min_iterations;
  r.max_iterations = max_iterations;
  return r;
}

OrientOptions ApplyOrientRecipe(const OrientRecipe& recipe, OrientOptions options) {
  options.quadrature = recipe.quadrature;
  options.mask_fill_sigma = recipe.mask_fill_sigma;
  options.iterations = std::clamp(options.iterations, recipe.min_iterations, recipe.max_iterations);
  return options;
}

}  // namespace hairgan
