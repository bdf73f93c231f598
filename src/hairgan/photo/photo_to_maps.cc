#include "hairgan/photo/photo_to_maps.h"

#include <cmath>

#include "hairgan/bust/pose_bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/photo/read_photo.h"

namespace hairgan {
namespace {

// Appends each stage's time to `timings` when it is done.
class StageTimer {
 public:
  explicit StageTimer(std::vector<StageTime>* timings) : timings_(timings) {}
  void Done(const std::string& stage) { timings_->push_back({stage, stopwatch_.Lap()}); }

 private:
  std::vector<StageTime>* timings_;
  Stopwatch stopwatch_;
};

}  // namespace

bool PersonMatteBuilt() {
#ifdef HAIRGAN_HAS_PERSON_MATTE
  return true;
#else
  return false;
#endif
}

void PhotoOptions::Check() const {
  GetPreset(preset);
  CheckArgument(
      landmarks.empty() || landmarks.size() == 68,
      "photo: landmarks must be 68 points (dlib order), got " + std::to_string(landmarks.size()));
  face.Check();
  align.Check();
  mask.Check();
#ifdef HAIRGAN_HAS_PERSON_MATTE
  matte.Check();
#endif
  orient.Check();
  diffuse.Check();
  cranium.Check();
  prior.Check();
}

PhotoResult PhotoToMaps(const PhotoOptions& options, const std::string& photo_path,
                        const Bust& bust) {
  options.Check();
  const int s = GetPreset(options.preset).image_size;
  PhotoResult r(bust);
  StageTimer timer(&r.timings);

  const Image photo = ReadPhoto(photo_path);
  r.photo_width = photo.width;
  r.photo_height = photo.height;
  timer.Done("read");
  const bool use_matte = options.mask_path.empty() && options.person_matte && PersonMatteBuilt();
  if (options.mask_path.empty() && options.person_matte && !PersonMatteBuilt())
    r.warnings.push_back(
        "this build has no person matte (built without libtorch): the hair mask comes from the "
        "landmarks and GrabCut alone and may take background as hair; check mask.png");
#ifdef HAIRGAN_HAS_PERSON_MATTE
  if (use_matte) LoadPersonMatteModel(options.matte);
#endif
  if (options.landmarks.empty()) {
    LoadFaceModels(options.face);
    timer.Done("models");
  } else if (use_matte) {
    timer.Done("models");
  }
  if (options.landmarks.empty()) {
    r.face = DetectFace(options.face, photo, photo_path);
    timer.Done("detect");
  } else {
    r.face.face_count = 1;
    r.face.landmarks = options.landmarks;
  }
  r.alignment = AlignToBust(options.align, r.face.landmarks, bust, s);
  for (const Eigen::Vector2d& q : r.face.landmarks)
    r.aligned_landmarks.push_back(r.alignment.PhotoToModel(q));
  timer.Done("align");
  r.aligned = WarpToModelSpace(photo, r.alignment, s, &r.coverage);
  timer.Done("warp");
#ifdef HAIRGAN_HAS_PERSON_MATTE
  if (use_matte) {
    PersonMatte matte = ComputeFaceMatte(options.matte, photo, r.face.landmarks);
    // A group photo or a collage: the person is the part of the matte nearer this face than
    // any other (a neighbour's hair is not this person's).
    if (!r.face.other_boxes.empty()) {
      const std::vector<uint8_t> own = NearestFaceRegion(r.face, photo.width, photo.height);
      for (size_t i = 0; i < own.size(); ++i)
        if (!own[i]) matte.probability.pixels[i] = 0;
    }
    r.person = WarpToModelSpace(matte.probability, r.alignment, s);
  }
#endif
  timer.Done("matte");
  r.posed_bust = PoseBust(r.alignment.pose, bust);
  r.bust_depth = BustDepthMap(r.posed_bust, s);
  timer.Done("depth");
  if (!options.mask_path.empty()) {
    UserMask user =
        ReadUserMask(options.mask_path, options.mask_space, s, photo.width, photo.height);
    r.mask = user.space == MaskSpace::kPhoto
                 ? WarpMaskToModelSpace(user.pixels, photo.width, photo.height, r.alignment, s)
                 : std::move(user.pixels);
    r.mask_space = user.space;
    r.mask_from_file = true;
  } else {
    r.mask = EstimateHairMask(options.mask, r.aligned, r.aligned_landmarks, r.bust_depth,
                              r.coverage, &r.mask_seeds, r.person.pixels, &r.warnings);
  }
  timer.Done("mask");
  const OrientationField field = EstimateOrientation(options.orient, r.aligned, r.mask);
  timer.Done("orient");
  const DirectionField prior = GrowthPrior(options.prior, r.posed_bust, s);
  timer.Done("prior");
  const DirectionField directed = ResolveAmbiguity(field, prior);
  r.directions = DiffuseDirections(options.diffuse, directed, r.mask);
  timer.Done("directions");
  r.x = EncodeMaps(r.directions, r.mask, r.bust_depth);
  timer.Done("encode");
  if (options.cranium.enabled && bust.SharesShapeWith(Bust::Procedural())) {
    r.cranium =
        FitCranium(options.cranium, r.posed_bust, r.bust_depth, r.person, r.mask, r.coverage);
    if (r.cranium.Fitted()) {
      r.posed_bust = PoseBust(r.alignment.pose,
                              Bust::Procedural(FittedBustOptions(r.cranium)).Posed(bust.pose()));
      r.fitted_x = EncodeMaps(r.directions, r.mask, BustDepthMap(r.posed_bust, s));
    }
  }
  timer.Done("cranium");
  return r;
}

Image PhotoOverlay(const PhotoResult& result) {
  const int s = result.aligned.width;
  Image out = result.aligned;
  const Image colours =
      DirectionColorView(result.directions, result.mask, /*use_confidence=*/false);
  for (int v = 0; v < s; ++v)
    for (int u = 0; u < s; ++u) {
      if (!result.mask[static_cast<size_t>(v) * s + u]) {
        for (int c = 0; c < 3; ++c) out.at(u, v, c) *= 0.6f;
        continue;
      }
      for (int c = 0; c < 3; ++c)
        out.at(u, v, c) = 0.35f * out.at(u, v, c) + 0.65f * colours.at(u, v, c);
    }
  auto dot = [&](const Eigen::Vector2d& p, float r, float g, float b) {
    const int radius = std::max(1, s / 256);
    for (int dv = -radius; dv <= radius; ++dv)
      for (int du = -radius; du <= radius; ++du) {
        const int u = static_cast<int>(std::floor(p.x())) + du;
        const int v = static_cast<int>(std::floor(p.y())) + dv;
        if (u < 0 || v < 0 || u >= s || v >= s) continue;
        out.at(u, v, 0) = r;
        out.at(u, v, 1) = g;
        out.at(u, v, 2) = b;
      }
  };
  for (const Eigen::Vector2d& p : ProjectBustLandmarks(result.posed_bust, Pose(), s))
    dot(p, 1, 0, 0);
  for (const Eigen::Vector2d& p : result.aligned_landmarks) dot(p, 0, 1, 0);
  return out;
}

}  // namespace hairgan
