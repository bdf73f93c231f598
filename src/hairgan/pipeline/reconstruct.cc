#include "hairgan/pipeline/reconstruct.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "hairgan/bust/pose_bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/core/threads.h"
#include "hairgan/net/inference.h"
#include "hairgan/orient/direction.h"
#include "hairgan/pipeline/model_lookup.h"
#include "hairgan/render/render.h"
#include "hairgan/render/views.h"
#include "hairgan/synth/warp_volume.h"
#include "hairgan/viewer/viewer.h"

namespace hairgan {

void ReconstructOptions::Check() const {
  photo.Check();
  synthesis.Check();
}

namespace {

// Checks the options and that the maps fit `preset`; the result holds the photo and its timings.
Reconstruction StartReconstruction(const ReconstructOptions& options, PhotoResult photo,
                                   const Preset& preset, const std::string& preset_role) {
  options.Check();
  CheckArgument(photo.x.width == preset.image_size && photo.x.channels == 4,
                "maps X are " + std::to_string(photo.x.width) + "², " + preset_role + " (" +
                    preset.name + ") expects " + std::to_string(preset.image_size) + "²");
  Reconstruction r(std::move(photo));
  r.preset = preset;
  r.timings = r.photo.timings;
  return r;
}

}  // namespace

Reconstruction ReconstructFromMaps(const ReconstructOptions& options, PhotoResult photo,
                                   const net::LoadedGenerator& generator) {
  Reconstruction r =
      StartReconstruction(options, std::move(photo), generator.preset, "the model's preset");

  const Stopwatch stopwatch;
  at::set_num_threads(ThreadCount());
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor in = net::TensorFromMaps(r.photo.x);
    net::Generator g = generator.generator;  // shares the module
    r.volume = net::VolumeFromTensor(net::FastGeneratorForward(g, in, options.forward));
  }
  r.timings.push_back({"generator", stopwatch.Seconds()});
  SynthesizeReconstruction(options, "the network's output volume", &r);
  return r;
}

Reconstruction ReconstructFromVolume(const ReconstructOptions& options, PhotoResult photo,
                                     Volume volume, const Preset& preset) {
  Reconstruction r = StartReconstruction(options, std::move(photo), preset, "preset");
  r.volume = std::move(volume);
  SynthesizeReconstruction(options, "the given volume", &r);
  return r;
}

void SynthesizeReconstruction(const ReconstructOptions& options, const std::string& volume_name,
                              Reconstruction* out) {
  Reconstruction& r = *out;
  const Stopwatch stopwatch;
  // The network predicts the hair of the training bust and the hair is grown on the bust fitted
  // to the photo: the volume moves with its cranium (synth/warp_volume.h).
  const bool warp = r.photo.cranium.Fitted();
  const Volume fitted = warp ? WarpVolumeToCranium(r.volume, r.photo.posed_bust.pose(),
                                                   FittedBustOptions(r.photo.cranium))
                             : Volume();
  SynthesisResult synthesis =
      SynthesizeHair(options.synthesis, warp ? fitted : r.volume, r.photo.posed_bust,
                     &r.photo.SynthesisMaps(), volume_name);
  r.hair = std::move(synthesis.hair);
  r.growth = synthesis.stats;
  r.deform = synthesis.deform_stats;
  r.scalp_cover = synthesis.crown_stats;
  CheckArgument(!r.hair.strands.empty(),
                volume_name + " covers no part of the scalp: no strand could grow");
  r.timings.push_back({"synthesis", stopwatch.Seconds()});
}

PhotoOptions PhotoOptionsForModel(const PhotoOptions& options,
                                  const net::LoadedGenerator& generator,
                                  const std::string& model_path) {
  PhotoOptions out = options;
  out.preset = generator.preset.name;
  const OrientRecipe recipe = generator.meta.contains("orient")
                                  ? OrientRecipeFromJson(generator.meta["orient"], model_path)
                                  : OrientRecipe();
  out.orient = ApplyOrientRecipe(recipe, out.orient);
  return out;
}

Reconstruction Reconstruct(const ReconstructOptions& options, const std::string& photo_path,
                           const Bust& bust) {
  options.Check();
  const std::string model_path =
      options.model_path.empty() ? DefaultModelPath() : options.model_path;
  const Stopwatch stopwatch;
  const net::LoadedGenerator generator = LoadModelForReconstruction(model_path);
  const double load_seconds = stopwatch.Seconds();
  const PhotoOptions photo_options = PhotoOptionsForModel(options.photo, generator, model_path);
  PhotoResult photo = PhotoToMaps(photo_options, photo_path, bust);
  photo.timings.insert(photo.timings.begin(), {"load model", load_seconds});
  Reconstruction r = ReconstructFromMaps(options, std::move(photo), generator);
  r.photo_path = photo_path;
  r.model_path = model_path;
  return r;
}

PhotoResult PhotoResultFromSample(const Maps& x, const Eigen::Vector3d& rotation_deg,
                                  const Bust& bust) {
  CheckArgument(x.channels == 4 && x.width == x.height, "sample maps must be [4, S, S]");
  PhotoResult r(bust);
  Pose pose;
  pose.angle_x_deg = rotation_deg.x();
  pose.angle_y_deg = rotation_deg.y();
  pose.angle_z_deg = rotation_deg.z();
  r.posed_bust = PoseBust(pose, bust);
  r.alignment.size = x.width;
  r.alignment.pose = pose;
  r.x = x;
  r.directions = DecodeMaps(x, &r.mask);  // mask: pixels with a direction in X
  r.aligned = DirectionColorView(r.directions, r.mask);
  r.face.face_count = 0;
  return r;
}

std::optional<Eigen::Vector3f> PhotoHairColor(const PhotoResult& photo) {
  if (photo.coverage.empty()) return MedianMaskedColor(photo.aligned, photo.mask);
  std::vector<uint8_t> seen = photo.mask;
  for (size_t i = 0; i < seen.size() && i < photo.coverage.size(); ++i)
    if (!photo.coverage[i]) seen[i] = 0;
  return MedianMaskedColor(photo.aligned, seen);
}

// How views.png and the metrics' front and back renders are drawn: `size` pixels, the turned bust
// drawn, the strands in the photo's hair colour (PhotoHairColor; RenderOptions' brown without).
RenderOptions PreviewRenderOptions(const Reconstruction& r, int size) {
  RenderOptions ro;
  ro.size = size;
  if (const auto color = PhotoHairColor(r.photo)) ro.hair_color = *color;
  return ro;
}

ReconstructionMetrics MeasureReconstruction(const Reconstruction& r) {
  ReconstructionMetrics m;
  const int s = r.photo.x.width;
  const Bust& turned = r.photo.posed_bust;
  // Front and back at S on the turned bust, which hides the hair behind it as the head does in the
  // photo and in X (drawing the bust changes no hair pixel: mask and directions are those of the
  // hair alone).
  const std::vector<RenderResult> seen =
      RenderViews(PreviewRenderOptions(r, s), r.hair, &turned, {View::kFront, View::kBack});
  const RenderResult& render = seen[0];
  std::vector<uint8_t> rendered(static_cast<size_t>(s) * s);
  std::vector<float> rdx(rendered.size()), rdy(rendered.size());
  for (size_t i = 0; i < rendered.size(); ++i) {
    rendered[i] = render.mask.pixels[i] > 0.5f;
    rdx[i] = render.direction.pixels[2 * i];
    rdy[i] = render.direction.pixels[2 * i + 1];
  }
  const DirectionField& photo_dirs = r.photo.directions;  // what X's channels 0–1 encode
  m.image = CompareImages(r.photo.mask, photo_dirs.dx, photo_dirs.dy, rendered, rdx, rdy);
  int64_t points = 0, inside = 0;
  for (const Strand& strand : r.hair.strands) {
    for (const Eigen::Vector3f& p : strand) {
      ++points;
      inside += turned.SignedDistance(p.cast<double>()) < -1e-4;  // roots sit on the scalp
    }
  }
  m.points_inside_bust = points ? double(inside) / points : 0.0;
  // Bare scalp inside the hair, seen from the front and the back.
  const ImageCamera camera(s);
  double brow_top = s;
  const std::vector<Eigen::Vector3d> landmarks = turned.Landmarks();
  for (int i = 17; i <= 26; ++i)
    brow_top = std::min(brow_top, camera.PointToPixel(landmarks[i]).y());
  m.scalp_holes_front =
      FindScalpHoles(seen[0].mask, seen[0].bust_mask, static_cast<int>(std::floor(brow_top)));
  m.scalp_holes_back = FindScalpHoles(seen[1].mask, seen[1].bust_mask);
  m.standing = CountStandingStrands(r.hair, turned.HeadCenter().y());
  m.front_view = seen[0].color;
  m.back_view = seen[1].color;
  return m;
}

}  // namespace hairgan
