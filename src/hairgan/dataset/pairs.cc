#include "hairgan/dataset/pairs.h"

#include <algorithm>

#include "hairgan/bust/bust.h"
#include "hairgan/bust/pose_bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"
#include "hairgan/dataset/volume_preview.h"

namespace hairgan {

void PairOptions::Check() const {
  GetPreset(preset);
  CheckArgument(min_orient_iterations >= 1 && max_orient_iterations >= min_orient_iterations &&
                    max_orient_iterations <= 10,
                "orientation iterations must satisfy 1 ≤ min ≤ max ≤ 10");
  render.Check();
  orient.Check();
  diffuse.Check();
  voxelize.Check();
}

int OrientIterations(const PairOptions& options, uint64_t seed) {
  Rng rng(seed ^ 0x6f7269656e74ULL);
  return options.min_orient_iterations +
         rng.UniformInt(options.max_orient_iterations - options.min_orient_iterations + 1);
}

TrainingPair MakeTrainingPair(const PairOptions& options, const HairModel& hair, const Bust& bust,
                              const Pose& pose, uint64_t seed) {
  options.Check();
  const Preset& preset = GetPreset(options.preset);
  const int s = preset.image_size;
  Rng rng(seed);
  TrainingPair pair;

  const HairModel posed_hair = ApplyPose(pose, hair);
  const Bust posed_bust = PoseBust(pose, bust);

  RenderOptions look = options.render;
  look.size = s;
  if (options.random_look) look = RandomRenderOptions(rng, look);
  pair.render = RenderStrands(look, posed_hair, &posed_bust);

  pair.mask.resize(static_cast<size_t>(s) * s);
  for (size_t i = 0; i < pair.mask.size(); ++i) pair.mask[i] = pair.render.mask.pixels[i] > 0.5f;

  pair.orient_iterations = OrientIterations(options, seed);
  OrientOptions orient = options.orient;
  orient.iterations = pair.orient_iterations;
  const OrientationField field = EstimateOrientation(orient, pair.render.color, pair.mask);

  // The projected strand direction of the render is the reference that removes the ambiguity.
  DirectionField reference(s, s);
  for (size_t i = 0; i < reference.dx.size(); ++i) {
    reference.dx[i] = pair.render.direction.pixels[2 * i];
    reference.dy[i] = pair.render.direction.pixels[2 * i + 1];
  }
  const DirectionField directed = ResolveAmbiguity(field, reference);
  const DirectionField filled = DiffuseDirections(options.diffuse, directed, pair.mask);
  pair.x = EncodeMaps(filled, pair.mask, BustDepthMap(posed_bust, s));

  pair.y = VoxelizeStrands(options.voxelize, posed_hair, VoxelGrid(preset), &posed_bust);
  return pair;
}

Image PairPreview(const TrainingPair& pair) {
  const int s = pair.x.width;
  std::vector<uint8_t> mask;
  const DirectionField decoded = DecodeMaps(pair.x, &mask);
  const Image direction = DirectionColorView(decoded, mask, /*use_confidence=*/false);
  const int scale = std::max(1, s / std::max(1, pair.y.height));
  const Image front = OrientationSliceImage(pair.y, SliceAxis::kDepth, pair.y.depth / 2, scale);
  const Image side = OrientationSliceImage(pair.y, SliceAxis::kColumn, pair.y.width / 2, scale);
  const int width = s * 4 + front.width + side.width;
  const int height = std::max({s, front.height, side.height});
  Image out(width, height, 3, 0.0f);
  auto paste = [&](const Image& img, int x0, auto sample) {
    for (int v = 0; v < img.height && v < height; ++v)
      for (int u = 0; u < img.width; ++u)
        for (int c = 0; c < 3; ++c) out.at(x0 + u, v, c) = sample(img, u, v, c);
  };
  paste(pair.render.color, 0, [](const Image& i, int u, int v, int c) { return i.at(u, v, c); });
  paste(direction, s, [](const Image& i, int u, int v, int c) { return i.at(u, v, c); });
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u)
      for (int c = 0; c < 3; ++c) {
        out.at(2 * s + u, v, c) = pair.x.at(2, v, u);
        out.at(3 * s + u, v, c) = pair.x.at(3, v, u);
      }
  paste(front, 4 * s, [](const Image& i, int u, int v, int c) { return i.at(u, v, c); });
  paste(side, 4 * s + front.width,
        [](const Image& i, int u, int v, int c) { return i.at(u, v, c); });
  return out;
}

}  // namespace hairgan
