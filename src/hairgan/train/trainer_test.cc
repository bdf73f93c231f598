#include "hairgan/train/trainer.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/eval/volume_metrics.h"
#include "hairgan/net/model_file.h"
#include "hairgan/train/test_support.h"

namespace hairgan::train {
namespace {

namespace fs = std::filesystem;

// Two structured samples at the tiny preset: an ellipsoidal blob of hair (different place and
// growth direction per sample) and maps that show its silhouette.
class BlobSource : public SampleSource {
 public:
  int64_t size() const override { return 2; }
  std::string Name(int64_t i) const override { return "blob" + std::to_string(i); }
  void Load(int64_t i, Maps* x, Volume* y) const override {
    const Preset& p = GetPreset("tiny");
    *y = Volume(3, p.depth, p.height, p.width);
    *x = Maps(4, p.image_size, p.image_size);
    const double cx = i == 0 ? 6 : 10, cy = i == 0 ? 5 : 9, cz = 6;
    const Eigen::Vector3f dir =
        i == 0 ? Eigen::Vector3f(0, -1, 0) : Eigen::Vector3f(0.6f, 0, -0.8f);
    for (int d = 0; d < p.depth; ++d)
      for (int h = 0; h < p.height; ++h)
        for (int w = 0; w < p.width; ++w) {
          const double r = std::pow((w - cx) / 4.5, 2) + std::pow((h - cy) / 4.0, 2) +
                           std::pow((d - cz) / 3.5, 2);
          if (r > 1) continue;
          for (int c = 0; c < 3; ++c) y->at(c, d, h, w) = dir[c];
          for (int v = h * 8; v < h * 8 + 8; ++v)
            for (int u = w * 8; u < w * 8 + 8; ++u) {
              x->at(0, v, u) = (dir.x() + 1) / 2;
              x->at(1, v, u) = (dir.y() + 1) / 2;
              x->at(2, v, u) = 1;
            }
        }
  }
};

TEST(Trainer, OverfitsTwoSamples) {
  SetThreadCount(0);
  at::set_num_threads(ThreadCount());
  TrainOptions o = TinyTestOptions();
  o.lr_g = 1e-3;  // a higher generator rate than the paper's, to overfit in few steps
  o.seed = 5;
  auto source = std::make_shared<BlobSource>();
  Trainer trainer(o);
  LoaderOptions lo;
  lo.batch_size = 2;
  lo.workers = 1;
  BatchLoader loader(lo, source, 0);
  double iou = 0;
  int steps = 0;
  for (; steps < 400 && iou < 0.9; ++steps) {
    trainer.Step(loader.Next());
    if (steps % 25 == 24) iou = Validate(trainer.generator(), *source, 2, trainer.device())["iou"];
  }
  EXPECT_GE(iou, 0.9) << "after " << steps << " steps";
}

TEST(Trainer, ResumeContinuesBitExactly) {
  at::set_num_threads(1);
  SetThreadCount(1);
  const fs::path dir = fs::temp_directory_path() / "hairgan_resume_test";
  fs::remove_all(dir);
  auto source = std::make_shared<RandomSource>("tiny", 6, 3);
  TrainOptions o = TinyTestOptions();
  o.iterations = 4;
  o.log_every = 1;
  o.checkpoint_every = 2;
  RunTraining(o, "", (dir / "straight").string(), false, source);
  o.iterations = 2;
  RunTraining(o, "", (dir / "resumed").string(), false, source);
  o.iterations = 4;
  RunTraining(o, "", (dir / "resumed").string(), true, source);
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  auto strip_seconds = [](const std::string& csv) {
    std::string out, line;
    std::istringstream in(csv);
    while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  const std::string a = strip_seconds(read(dir / "straight" / "train_log.csv"));
  const std::string b = strip_seconds(read(dir / "resumed" / "train_log.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 5);  // header + 4 steps
  EXPECT_EQ(a, b);
  // Only the newest checkpoints are kept, and the model file exists.
  EXPECT_TRUE(fs::exists(dir / "resumed" / "checkpoints" / "step_00000004.pt"));
  EXPECT_TRUE(fs::exists(dir / "resumed" / "model.pt"));
  fs::remove_all(dir);
  SetThreadCount(0);
}

// A resumed trainer takes its learning rates from its options, not from the checkpoint: a run may
// be resumed with lower rates to fine-tune. (Debian's libtorch 1.13 does this by itself; the test
// guards it for libtorch versions whose optimiser load restores the saved rates.)
TEST(Trainer, ResumeAppliesTheOptionsLearningRates) {
  at::set_num_threads(ThreadCount());
  const fs::path path = fs::temp_directory_path() / "hairgan_lr_resume_test.pt";
  auto source = std::make_shared<BlobSource>();
  const Batch batch = LoadBatch(*source, {0, 1}, 0);
  TrainOptions o = TinyTestOptions();
  o.lr_g = 1e-3;
  {
    Trainer trainer(o);
    trainer.Step(batch);
    trainer.SaveCheckpoint(path.string());
  }
  auto change_after_one_step = [&](double lr_g) {
    TrainOptions resumed = o;
    resumed.lr_g = lr_g;
    Trainer trainer(resumed);
    trainer.LoadCheckpoint(path.string());
    std::vector<torch::Tensor> before;
    for (const torch::Tensor& p : trainer.generator()->parameters()) before.push_back(p.clone());
    trainer.Step(batch);
    double change = 0;
    const std::vector<torch::Tensor> after = trainer.generator()->parameters();
    for (size_t i = 0; i < after.size(); ++i)
      change = std::max(change, (after[i] - before[i]).abs().max().item<double>());
    return change;
  };
  const double same = change_after_one_step(1e-3), lowered = change_after_one_step(1e-6);
  std::printf(
      "largest generator parameter change of one resumed step: %.3g (lr 1e-3), %.3g (1e-6)\n", same,
      lowered);
  // Adam moves each parameter by about lr per step.
  EXPECT_GT(same, 3e-4);
  EXPECT_LT(lowered, 3e-6);
  fs::remove(path);
}

// best_model.pt holds the generator of the best validation IoU, also across a resume.
TEST(Trainer, KeepsTheBestValidatedGenerator) {
  at::set_num_threads(ThreadCount());
  const fs::path dir = fs::temp_directory_path() / "hairgan_best_model_test";
  fs::remove_all(dir);
  auto source = std::make_shared<BlobSource>();
  TrainOptions o = TinyTestOptions();
  o.lr_g = 1e-3;
  o.validate_every = 5;
  o.validation_samples = 2;
  o.checkpoint_every = 10;
  o.iterations = 20;
  RunTraining(o, "", dir.string(), false, source, source);
  o.iterations = 40;
  RunTraining(o, "", dir.string(), true, source, source);
  std::ifstream log(dir / "val_log.csv");
  std::string line;
  std::getline(log, line);  // header
  double best = -1;
  int64_t best_step = 0, rows = 0;
  while (std::getline(log, line)) {
    ++rows;
    const int64_t step = std::stoll(line.substr(0, line.find(',')));
    const double iou = std::stod(line.substr(line.find(',') + 1));
    if (iou > best) best = iou, best_step = step;
  }
  EXPECT_EQ(rows, 8);
  net::LoadedGenerator g = net::LoadGenerator((dir / "best_model.pt").string());
  EXPECT_EQ(g.meta["step"].get<int64_t>(), best_step);
  EXPECT_NEAR(g.meta["validation"]["iou"].get<double>(), best, 1e-4);
  // No dataset folder (a custom source): the authors' orientation recipe is recorded.
  EXPECT_EQ(g.meta["orient"], ToJson(OrientRecipe()));
  // The stored generator is the one that scored it.
  const double rescored = Validate(g.generator, *source, 2, torch::kCPU)["iou"].get<double>();
  EXPECT_NEAR(rescored, best, 1e-4);
}

TEST(Trainer, StartsFromAGivenGeneratorOfTheSamePreset) {
  const fs::path dir = fs::temp_directory_path() / "hairgan_init_generator_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  TrainOptions o = TinyTestOptions();
  o.seed = 7;
  Trainer donor(o);
  net::SaveGenerator((dir / "start.pt").string(), donor.generator());
  o.seed = 1;
  Trainer fresh(o);
  o.init_generator = (dir / "start.pt").string();
  Trainer started(o);
  const auto want = donor.generator()->named_parameters();
  const auto other = fresh.generator()->named_parameters();
  int64_t compared = 0;
  for (const auto& p : started.generator()->named_parameters()) {
    EXPECT_TRUE(torch::equal(p.value(), want[p.key()])) << p.key();
    EXPECT_FALSE(torch::equal(p.value(), other[p.key()])) << p.key();
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<int64_t>(want.size()));
  EXPECT_GT(compared, 10);
  // The critic is not taken from anywhere: the seeded one.
  const auto d_fresh = fresh.discriminator()->parameters();
  const auto d_started = started.discriminator()->parameters();
  ASSERT_EQ(d_fresh.size(), d_started.size());
  for (size_t i = 0; i < d_fresh.size(); ++i) EXPECT_TRUE(torch::equal(d_fresh[i], d_started[i]));
  // Another preset's generator, a missing file: errors naming them.
  TrainOptions cpu = TinyTestOptions();
  cpu.preset = "cpu";
  Trainer cpu_trainer(cpu);
  net::SaveGenerator((dir / "cpu.pt").string(), cpu_trainer.generator());
  o.init_generator = (dir / "cpu.pt").string();
  try {
    Trainer mismatched(o);
    ADD_FAILURE() << "a cpu generator was taken for a tiny run";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("cpu.pt"), std::string::npos) << e.what();
  }
  o.init_generator = (dir / "missing.pt").string();
  EXPECT_THROW(Trainer missing(o), IoError);
  fs::remove_all(dir);
}

TEST(Trainer, CudaDeviceWorksOrFailsAtOnce) {
  TrainOptions o = TinyTestOptions();
  o.device = "cuda";
  if (torch::cuda::is_available()) {
    Trainer t(o);
    EXPECT_TRUE(t.device().is_cuda());
    return;
  }
  try {
    Trainer t(o);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("no CUDA device"), std::string::npos);
  }
}

// Distributed: two processes (distributed_worker.cc, started with the torchrun variables) train
// with a per-rank batch of 1; a single process trains with the same global batch of 2.
TEST(Distributed, TwoProcessesMatchOne) {
  const fs::path out = fs::temp_directory_path() / ("hairgan_dist_" + std::to_string(::getpid()));
  const int port = 29500 + ::getpid() % 2000;
  std::vector<pid_t> children;
  for (int rank = 0; rank < 2; ++rank) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::setenv("MASTER_ADDR", "127.0.0.1", 1);
      ::setenv("MASTER_PORT", std::to_string(port).c_str(), 1);
      ::setenv("RANK", std::to_string(rank).c_str(), 1);
      ::setenv("WORLD_SIZE", "2", 1);
      ::execl(HAIRGAN_DIST_WORKER, HAIRGAN_DIST_WORKER, out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "worker failed";
  }
  auto read = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::vector<char> b((std::istreambuf_iterator<char>(f)), {});
    std::vector<float> v(b.size() / sizeof(float));
    std::memcpy(v.data(), b.data(), v.size() * sizeof(float));
    return v;
  };
  const std::vector<float> r0 = read(out.string() + ".0"), r1 = read(out.string() + ".1");
  ASSERT_FALSE(r0.empty());
  ASSERT_EQ(r0.size(), r1.size());
  EXPECT_EQ(r0, r1) << "ranks diverged";
  at::set_num_threads(1);
  TrainOptions o = TinyTestOptions();
  o.batch_size = 2;
  Trainer single(o);
  TrainSteps(single, std::make_shared<RandomSource>("tiny", 4, 9), 0, 1, 2, 3);
  const std::vector<float> s = FlattenParameters(single.generator());
  ASSERT_EQ(s.size(), r0.size());
  double max_diff = 0, max_abs = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    max_diff = std::max<double>(max_diff, std::abs(s[i] - r0[i]));
    max_abs = std::max<double>(max_abs, std::abs(s[i]));
  }
  EXPECT_LT(max_diff, 1e-4 * std::max(1.0, max_abs)) << "distributed != single process";
  fs::remove(out.string() + ".0");
  fs::remove(out.string() + ".1");
}

}  // namespace
}  // namespace hairgan::train
