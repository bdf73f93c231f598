#include "hairgan/pipeline/reconstruct.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/threads.h"
#include "hairgan/dataset/pairs.h"
#include "hairgan/eval/volume_metrics.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/io/volume_npy.h"
#include "hairgan/pipeline/reconstruction_output.h"
#include "hairgan/render/render.h"
#include "hairgan/train/loader.h"
#include "hairgan/train/trainer.h"
#include "hairgan/viewer/viewer.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

// One training pair as a sample source.
class OnePairSource : public train::SampleSource {
 public:
  explicit OnePairSource(TrainingPair pair) : pair_(std::move(pair)) {}
  int64_t size() const override { return 1; }
  std::string Name(int64_t) const override { return "portrait"; }
  void Load(int64_t, Maps* x, Volume* y) const override {
    *x = pair_.x;
    *y = pair_.y;
  }

 private:
  TrainingPair pair_;
};

// The test world, built once: a bob hairstyle on the procedural bust, its rendered "portrait"
// (512², bust and hair, the camera of DESIGN.md §2), and a tiny-preset generator overfitted to the
// pair of that hairstyle (so the network's answer is a known volume).
struct World {
  fs::path dir;
  Bust bust = Bust::Procedural();
  HairModel hair;
  std::string photo_path, model_path;
  std::vector<Eigen::Vector2d> landmarks;  // projected bust landmarks in the portrait, pixels
  double train_iou = 0;
  ~World() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const World& GetWorld() {
  static const std::unique_ptr<World> world = [] {
    SetThreadCount(0);
    at::set_num_threads(ThreadCount());
    auto w = std::make_unique<World>();
    w->dir = fs::temp_directory_path() / ("hairgan_pipeline_test_" + std::to_string(getpid()));
    fs::remove_all(w->dir);
    fs::create_directories(w->dir);
    Rng rng(11);
    HairstyleParams params = RandomHairstyleParams(Family::kBob, rng);
    params.strand_count = 1500;
    params.points_per_strand = 40;
    w->hair = GenerateHairstyle(params, w->bust);

    RenderOptions ro;
    ro.size = 512;
    const RenderResult portrait = RenderStrands(ro, w->hair, &w->bust);
    w->photo_path = (w->dir / "portrait.png").string();
    WritePng(w->photo_path, portrait.color);
    const ImageCamera camera(512);
    for (const Eigen::Vector3d& p : w->bust.Landmarks())
      w->landmarks.push_back(camera.PointToPixel(p));

    PairOptions po;
    po.preset = "tiny";
    po.random_look = false;
    TrainingPair pair = MakeTrainingPair(po, w->hair, w->bust, Pose{}, 3);
    auto source = std::make_shared<OnePairSource>(pair);
    train::TrainOptions to;
    to.preset = "tiny";
    to.batch_size = 1;
    to.quiet = true;
    to.validate_every = 0;
    to.loader_workers = 1;
    to.lr_g = 1e-3;
    to.seed = 4;
    train::Trainer trainer(to);
    train::LoaderOptions lo;
    lo.batch_size = 1;
    lo.workers = 1;
    train::BatchLoader loader(lo, source, 0);
    for (int step = 0; step < 400 && w->train_iou < 0.85; ++step) {
      trainer.Step(loader.Next());
      if (step % 25 == 24)
        w->train_iou = train::Validate(trainer.generator(), *source, 1, trainer.device())["iou"];
    }
    w->model_path = (w->dir / "tiny.pt").string();
    net::SaveGenerator(w->model_path, trainer.generator());
    return w;
  }();
  return *world;
}

ReconstructOptions TestOptions(const World& w) {
  ReconstructOptions o;
  o.model_path = w.model_path;
  o.photo.landmarks = w.landmarks;  // the rendered bust has no face a detector would find
  o.synthesis.growth.strand_count = 1500;
  o.synthesis.growth.points_per_strand = 30;
  return o;
}

TEST(Reconstruct, EndToEndOnARenderedPortraitAtTiny) {
  const World& w = GetWorld();
  ASSERT_GE(w.train_iou, 0.85);
  const Reconstruction r = Reconstruct(TestOptions(w), w.photo_path, w.bust);
  EXPECT_EQ(r.preset.name, "tiny");
  ASSERT_EQ(r.photo.x.width, 128);
  EXPECT_EQ(r.volume.depth, 12);
  EXPECT_GT(r.hair.strands.size(), 1000u);
  // The portrait is the bust itself: the alignment must be (nearly) the identity at 128/512.
  EXPECT_NEAR(r.photo.alignment.scale, 0.25, 0.01);

  const ReconstructionMetrics m = MeasureReconstruction(r);
  EXPECT_EQ(m.points_inside_bust, 0.0);
  // Measured: IoU 0.57 (precision 0.66, recall 0.80: at 45 mm voxels the regrown bob is wider
  // than the automatic mask, and the head hides some of it), 32.7° undirected, 34.5° directed. The
  // bounds keep a margin for the tiny preset.
  EXPECT_GT(m.image.silhouette_iou, 0.5) << "mask vs rendered reconstruction";
  EXPECT_GT(m.image.recall, 0.7);
  EXPECT_LT(m.image.undirected_angle_deg, 38.0);
  EXPECT_LT(m.image.directed_angle_deg, 40.0) << "strands grow the wrong way";
  for (const Strand& s : r.hair.strands)
    for (const Eigen::Vector3f& p : s) ASSERT_TRUE(ModelBox::Contains(p.cast<double>()));

  const fs::path out = w.dir / "out";
  std::vector<StageTime> timings = r.timings;
  const std::vector<std::string> files =
      WriteReconstruction(OutputOptions{}, r, m, out.string(), &timings);
  for (const char* name :
       {"hair.data", "hair.hair", "hair.usda", "hair.ply", "bust.obj", "volume.npy", "x.npy",
        "aligned.png", "mask.png", "person.png", "orientation.png", "confidence.png", "depth.png",
        "overlay.png", "views.png", "viewer.html", "report.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
    EXPECT_GT(fs::file_size(out / name), 0u) << name;
  }
  EXPECT_EQ(ReadHairModel((out / "hair.data").string()).strands.size(), r.hair.strands.size());
  // bust.obj is the turned bust the strands were grown on (not the unturned one).
  const TriangleMesh turned = r.photo.posed_bust.Mesh();
  const TriangleMesh written = ReadMeshObj((out / "bust.obj").string());
  ASSERT_EQ(written.vertices.size(), turned.vertices.size());
  EXPECT_EQ(written.faces.size(), turned.faces.size());
  double worst = 0;
  for (size_t i = 0; i < turned.vertices.size(); ++i)
    worst = std::max(worst, double((written.vertices[i] - turned.vertices[i]).norm()));
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(ReadVolumeNpy((out / "volume.npy").string()).VoxelCount(), r.volume.VoxelCount());
  // The hair colour of the portrait (RenderOptions' brown, shaded) is measured inside the mask:
  // brown (red > green > blue) in the report, and the page embeds the aligned photo.
  const auto color = PhotoHairColor(r.photo);
  ASSERT_TRUE(color.has_value());
  EXPECT_GT(color->x(), color->y());
  EXPECT_GT(color->y(), color->z());
  EXPECT_GT(color->x(), 0.1f);
  EXPECT_LT(color->x(), 0.7f);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(out / "report.json"));
  ASSERT_EQ(report["hair_color_srgb"].size(), 3u);
  for (int c = 0; c < 3; ++c)
    EXPECT_FLOAT_EQ(report["hair_color_srgb"][c].get<float>(), (*color)[c]);
  std::ifstream page_file(out / "viewer.html");
  const std::string page((std::istreambuf_iterator<char>(page_file)), {});
  EXPECT_NE(page.find("\"format\":\"hairgan-viewer/1\""), std::string::npos);
  EXPECT_NE(page.find("<img id=\"hairgan-photo\" alt=\"\" hidden src=\"data:image/png;base64,"),
            std::string::npos);
  const Image mask = ReadPng((out / "mask.png").string());
  EXPECT_EQ(mask.width, 128);
  EXPECT_EQ(timings.back().stage, "write");
  // Nothing but the output folder itself was left beside it.
  for (const auto& entry : fs::directory_iterator(w.dir))
    EXPECT_EQ(entry.path().filename().string().find(".out.partial"), std::string::npos);
}

// The hair colour is measured over the mask's pixels inside the photo only: a mask continued
// past the photo's edge (hair_mask.h outside_band_m) lies over black there.
TEST(PhotoHairColor, OnlyThePhotosPixelsCount) {
  PhotoResult photo{Bust::Procedural()};
  photo.aligned = Image(4, 4, 3, 0.0f);  // black, as outside the photo
  photo.mask.assign(16, 1);
  photo.coverage.assign(16, 0);
  for (int i = 0; i < 4; ++i) {  // the top row lies in the photo: brown hair
    photo.coverage[i] = 1;
    photo.aligned.at(i, 0, 0) = 0.5f, photo.aligned.at(i, 0, 1) = 0.3f,
                           photo.aligned.at(i, 0, 2) = 0.2f;
  }
  const auto brown = PhotoHairColor(photo);
  ASSERT_TRUE(brown.has_value());
  EXPECT_FLOAT_EQ(brown->x(), 0.5f);
  EXPECT_FLOAT_EQ(brown->z(), 0.2f);
  // Without coverage (maps from a sample) the whole mask counts: 12 black pixels of 16.
  photo.coverage.clear();
  EXPECT_FLOAT_EQ(PhotoHairColor(photo)->x(), 0.0f);
  // No mask pixel in the photo: no colour.
  photo.coverage.assign(16, 0);
  EXPECT_FALSE(PhotoHairColor(photo).has_value());
}

// A photo is oriented the way the model's training data were: the recipe in the model's meta
// (quadrature, fill, iterations clamped into its range); without one, the authors' method.
TEST(Reconstruct, PhotoOptionsFollowTheModelsOrientRecipe) {
  net::LoadedGenerator g;
  g.preset = GetPreset("tiny");
  PhotoOptions base;
  base.orient.iterations = 3;
  const PhotoOptions plain = PhotoOptionsForModel(base, g, "m.pt");
  EXPECT_EQ(plain.preset, "tiny");
  EXPECT_FALSE(plain.orient.quadrature);
  EXPECT_EQ(plain.orient.mask_fill_sigma, 0.0);
  EXPECT_EQ(plain.orient.iterations, 3);
  g.meta["orient"] = {
      {"quadrature", true}, {"mask_fill_sigma", 4.0}, {"min_iterations", 1}, {"max_iterations", 1}};
  const PhotoOptions recorded = PhotoOptionsForModel(base, g, "m.pt");
  EXPECT_TRUE(recorded.orient.quadrature);
  EXPECT_EQ(recorded.orient.mask_fill_sigma, 4.0);
  EXPECT_EQ(recorded.orient.iterations, 1);
  g.meta["orient"] = {{"max_iterations", 20}};
  try {
    PhotoOptionsForModel(base, g, "m.pt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("m.pt"), std::string::npos);
  }
}

TEST(Reconstruct, MissingModelIsAClearError) {
  const World& w = GetWorld();
  ReconstructOptions o = TestOptions(w);
  o.model_path = (w.dir / "no_such_model.pt").string();
  try {
    Reconstruct(o, w.photo_path, w.bust);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("model file not found: " + o.model_path),
              std::string::npos)
        << e.what();
  }
}

TEST(WriteReconstruction, BlenderCommandOpensTheWrittenFiles) {
  OutputOptions o;
  EXPECT_EQ(BlenderCommand(o, "out/a", "/src/scripts/blender_import_hair.py"),
            "blender --python /src/scripts/blender_import_hair.py -- out/a/hair.data --bust "
            "out/a/bust.obj");
  o.strand_formats = {".usda", ".hair"};
  o.write_bust = false;
  EXPECT_EQ(BlenderCommand(o, "my out/it's", "s.py"),
            "blender --python s.py -- 'my out/it'\\''s/hair.hair'");
  o.strand_formats = {".ply"};
  EXPECT_EQ(BlenderCommand(o, "out", "s.py"), "");  // nothing the script reads
  o.strand_formats = {".data"};
  EXPECT_EQ(BlenderCommand(o, "out", ""), "");  // no script found
  // The script is found from the build tree's executable or the compiled-in source folder.
  const std::string script = BlenderImportScriptPath();
  EXPECT_TRUE(fs::is_regular_file(script)) << "'" << script << "'";
  EXPECT_EQ(fs::path(script).filename(), "blender_import_hair.py");
}

TEST(WriteReconstruction, FailureLeavesNothingBehind) {
  const World& w = GetWorld();
  const Reconstruction r = Reconstruct(TestOptions(w), w.photo_path, w.bust);
  const ReconstructionMetrics m = MeasureReconstruction(r);
  // An output "folder" that is a file: refused before anything is written.
  const fs::path file = w.dir / "a_file";
  std::ofstream(file) << "x";
  EXPECT_THROW(WriteReconstruction(OutputOptions{}, r, m, file.string()), InvalidArgument);
  // A folder of someone else's files is refused and left alone.
  const fs::path foreign = w.dir / "foreign";
  fs::create_directories(foreign);
  std::ofstream(foreign / "keep.txt") << "mine";
  EXPECT_THROW(WriteReconstruction(OutputOptions{}, r, m, foreign.string()), InvalidArgument);
  EXPECT_TRUE(fs::is_regular_file(foreign / "keep.txt"));
  // A failure midway (the strand and volume files are written, then the aligned photo is not: it
  // is empty) leaves an earlier reconstruction as it was.
  const fs::path earlier = w.dir / "earlier";
  WriteReconstruction(OutputOptions{}, r, m, earlier.string());
  const auto before = fs::last_write_time(earlier / "hair.data");
  Reconstruction broken = r;
  broken.photo.aligned = Image();
  EXPECT_ANY_THROW(WriteReconstruction(OutputOptions{}, broken, m, earlier.string()));
  EXPECT_EQ(fs::last_write_time(earlier / "hair.data"), before);
  EXPECT_TRUE(fs::is_regular_file(earlier / "report.json"));
  // Writing again over an earlier reconstruction replaces it.
  WriteReconstruction(OutputOptions{}, r, m, earlier.string());
  EXPECT_TRUE(fs::is_regular_file(earlier / "report.json"));
  for (const auto& entry : fs::directory_iterator(w.dir))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace hairgan
