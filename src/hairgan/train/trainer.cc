#include "hairgan/train/trainer.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/core/random.h"
#include "hairgan/core/threads.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/eval/volume_metrics.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/model_file.h"

namespace hairgan::train {

namespace fs = std::filesystem;

std::atomic<bool> g_stop_requested{false};

void TrainOptions::Check() const {
  GetPreset(preset);
  CheckArgument(iterations >= 0, "iterations must be ≥ 0");
  CheckArgument(batch_size >= 1, "batch size must be ≥ 1");
  CheckArgument(device == "cpu" || device == "cuda",
                "device must be cpu or cuda, got '" + device + "'");
  CheckArgument(lr_d > 0 && lr_g > 0, "learning rates must be positive");
  CheckArgument(beta1 >= 0 && beta1 < 1 && beta2 >= 0 && beta2 < 1, "Adam betas must be in [0, 1)");
  CheckArgument(log_every >= 1 && checkpoint_every >= 1, "log / checkpoint intervals must be ≥ 1");
  CheckArgument(validate_every >= 0 && validation_samples >= 1, "bad validation settings");
  CheckArgument(keep_checkpoints >= 1, "keep at least one checkpoint");
  losses.Check();
}

nlohmann::json TrainOptions::ToJson() const {
  return {{"preset", preset},
          {"iterations", iterations},
          {"batch_size", batch_size},
          {"device", device},
          {"lr_d", lr_d},
          {"lr_g", lr_g},
          {"beta1", beta1},
          {"beta2", beta2},
          {"lambda_gp", losses.lambda_gp},
          {"alpha", losses.alpha},
          {"beta", losses.beta},
          {"adversarial", losses.adversarial},
          {"content_layers", losses.content_layers},
          {"style_layers", losses.style_layers},
          {"seed", seed}};
}

namespace {

torch::Device ChooseDevice(const std::string& device) {
  if (device == "cuda") {
    if (!torch::cuda::is_available()) {
      throw InvalidArgument(
          "--device cuda: no CUDA device is available (this libtorch was built without CUDA or "
          "sees no GPU); use --device cpu");
    }
    return torch::Device(torch::kCUDA);
  }
  return torch::Device(torch::kCPU);
}

// ε per sample for the gradient penalty of `step`: a pure function of (seed, step).
torch::Tensor Epsilon(uint64_t seed, int64_t step, int batch, int rank) {
  Rng rng = Rng::ForTask(seed ^ 0x6570734c4f4e5eULL, static_cast<uint64_t>(step));
  std::vector<float> e(static_cast<size_t>(batch) * (rank + 1));
  for (float& v : e) v = static_cast<float>(rng.Uniform());
  return torch::from_blob(e.data() + static_cast<size_t>(batch) * rank, {batch}).clone();
}

}  // namespace

Trainer::Trainer(const TrainOptions& options, std::shared_ptr<Distributed> distributed)
    : options_(options),
      preset_(GetPreset(options.preset)),
      device_(ChooseDevice(options.device)),
      distributed_(std::move(distributed)) {
  options_.Check();
  torch::manual_seed(options_.seed);
  generator_ = net::Generator(preset_);
  discriminator_ = net::Discriminator(preset_);
  generator_->to(device_);
  discriminator_->to(device_);
  if (distributed_) {
    // Identical start on every rank: rank 0's initial parameters.
    std::vector<torch::Tensor> params = generator_->parameters();
    for (const torch::Tensor& p : discriminator_->parameters()) params.push_back(p);
    torch::NoGradGuard no_grad;
    distributed_->Broadcast(params, 0);
  }
  optimizer_g_ = std::make_unique<torch::optim::Adam>(
      generator_->parameters(),
      torch::optim::AdamOptions(options_.lr_g).betas({options_.beta1, options_.beta2}));
  optimizer_d_ = std::make_unique<torch::optim::Adam>(
      discriminator_->parameters(),
      torch::optim::AdamOptions(options_.lr_d).betas({options_.beta1, options_.beta2}));
}

StepResult Trainer::Step(const Batch& batch) {
  generator_->train();
  discriminator_->train();
  const torch::Tensor maps = batch.maps.to(device_);
  const torch::Tensor real = batch.volumes.to(device_);
  const int rank = distributed_ ? distributed_->rank() : 0;
  const torch::Tensor epsilon =
      Epsilon(options_.seed, step_, static_cast<int>(maps.size(0)), rank).to(device_);
  StepResult result;

  // Ỹ once; the critic step sees it detached, the generator step through the updated critic.
  const torch::Tensor fake = generator_->forward(maps);

  optimizer_d_->zero_grad();
  const DiscriminatorLoss ld =
      ComputeDiscriminatorLoss(options_.losses, discriminator_, maps, real, fake.detach(), epsilon);
  ld.total.backward();
  if (distributed_) {
    std::vector<torch::Tensor> grads = Gradients(*discriminator_);
    distributed_->AllReduceMean(grads);
  }
  optimizer_d_->step();

  optimizer_g_->zero_grad();
  const GeneratorLoss lg = ComputeGeneratorLoss(options_.losses, discriminator_, maps, real, fake);
  lg.total.backward();
  if (distributed_) {
    std::vector<torch::Tensor> grads = Gradients(*generator_);
    distributed_->AllReduceMean(grads);
  }
  optimizer_g_->step();

  ++step_;
  result.step = step_;
  result.loss_d = ld.total.item<double>();
  result.wasserstein = ld.wasserstein;
  result.gradient_penalty = ld.gradient_penalty;
  result.loss_g = lg.total.item<double>();
  result.content = lg.content;
  result.style = lg.style;
  return result;
}

void Trainer::SaveCheckpoint(const std::string& path) const {
  torch::serialize::OutputArchive archive, g, d, og, od;
  generator_->save(g);
  discriminator_->save(d);
  optimizer_g_->save(og);
  optimizer_d_->save(od);
  archive.write("generator", g);
  archive.write("discriminator", d);
  archive.write("optimizer_g", og);
  archive.write("optimizer_d", od);
  archive.write("step", torch::tensor(step_, torch::kInt64));
  archive.write("options", c10::IValue(options_.ToJson().dump()));
  archive.write("preset", c10::IValue(preset_.name));
  std::ostringstream bytes;
  archive.save_to(bytes);
  const std::string data = bytes.str();
  AtomicWrite(path, [&](std::ostream& out) {
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
  });
}

namespace {

void SetLearningRate(torch::optim::Adam& optimizer, double lr) {
  for (torch::optim::OptimizerParamGroup& group : optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

}  // namespace

void Trainer::LoadCheckpoint(const std::string& path) {
  torch::serialize::InputArchive archive, g, d, og, od;
  try {
    archive.load_from(path, device_);
  } catch (const c10::Error& e) {
    throw FormatError(path, -1, "not a readable hairgan checkpoint");
  }
  c10::IValue preset;
  archive.read("preset", preset);
  if (!preset.isString() || preset.toStringRef() != preset_.name) {
    throw FormatError(path, -1,
                      "checkpoint was made for preset '" +
                          (preset.isString() ? preset.toStringRef() : std::string("?")) +
                          "', not '" + preset_.name + "'");
  }
  archive.read("generator", g);
  archive.read("discriminator", d);
  archive.read("optimizer_g", og);
  archive.read("optimizer_d", od);
  generator_->load(g);
  discriminator_->load(d);
  optimizer_g_->load(og);
  optimizer_d_->load(od);
  // The rates are the options' (a run may be resumed with lower ones to fine-tune); Adam's moments
  // and step counts are the checkpoint's. libtorch 1.13's Optimizer::load already keeps the
  // constructed options (it reads the saved ones only to match the state); setting them here keeps
  // that true with a libtorch whose load restores the saved options.
  SetLearningRate(*optimizer_g_, options_.lr_g);
  SetLearningRate(*optimizer_d_, options_.lr_d);
  torch::Tensor step;
  archive.read("step", step);
  step_ = step.item<int64_t>();
}

nlohmann::json Validate(net::Generator& generator, const SampleSource& source, int max_samples,
                        torch::Device device) {
  torch::NoGradGuard no_grad;
  generator->eval();
  const std::vector<int64_t> picked = EvenlySpacedIndices(source.size(), max_samples);
  const int64_t n = static_cast<int64_t>(picked.size());
  std::vector<VolumeMetrics> all;
  for (int64_t i : picked) {
    const Batch b = LoadBatch(source, {i}, 0);
    const torch::Tensor out = generator->forward(b.maps.to(device));
    const Volume pred = net::VolumeFromTensor(out), truth = net::VolumeFromTensor(b.volumes);
    all.push_back(CompareVolumes(pred, truth));
  }
  generator->train();
  const VolumeMetrics m = AverageMetrics(all);
  return {{"iou", m.iou},
          {"precision", m.precision},
          {"recall", m.recall},
          {"directed_angle_deg", m.directed_angle_deg},
          {"undirected_angle_deg", m.undirected_angle_deg},
          {"samples", n}};
}

namespace {

std::string CheckpointName(int64_t step) {
  char name[64];
  std::snprintf(name, sizeof(name), "step_%08lld.pt", static_cast<long long>(step));
  return name;
}

// Checkpoints in `dir`, oldest first.
std::vector<fs::path> ListCheckpoints(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("step_", 0) == 0 && e.path().extension() == ".pt") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void AppendLine(const fs::path& path, const std::string& header, const std::string& line) {
  const bool fresh = !fs::exists(path);
  std::ofstream out(path, std::ios::app);
  if (!out) throw IoError(path.string() + ": cannot open for appending");
  if (fresh) out << header << "\n";
  out << line << "\n";
  if (!out) throw IoError(path.string() + ": write failed");
}

// Cuts a CSV log back to the rows of steps ≤ `step` (after a resume from an older checkpoint).
void TruncateLog(const fs::path& path, int64_t step) {
  if (!fs::exists(path)) return;
  std::ifstream in(path);
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || std::stoll(line.substr(0, line.find(','))) <= step) kept += line + "\n";
    header = false;
  }
  in.close();
  AtomicWrite(path.string(), [&](std::ostream& out) { out << kept; });
}

extern "C" void HandleStopSignal(int) { g_stop_requested = true; }

}  // namespace

TrainSummary RunTraining(const TrainOptions& options, const std::string& data_dir,
                         const std::string& run_dir, bool resume,
                         std::shared_ptr<const SampleSource> train_source,
                         std::shared_ptr<const SampleSource> val_source) {
  options.Check();
  at::set_num_threads(ThreadCount());
  std::shared_ptr<Distributed> distributed = Distributed::FromEnvironment();
  const int rank = distributed ? distributed->rank() : 0;
  const bool writer = rank == 0;
  if (!train_source)
    train_source = std::make_shared<DatasetSource>(data_dir, "train", options.preset);
  if (!val_source && options.validate_every > 0 && !data_dir.empty()) {
    try {
      val_source = std::make_shared<DatasetSource>(data_dir, "val", options.preset);
    } catch (const InvalidArgument&) {
      val_source = nullptr;  // no validation split: validation is skipped (said below)
    }
  }
  const fs::path run(run_dir), checkpoints = run / "checkpoints";
  MakeDirectories(checkpoints.string());
  Trainer trainer(options, distributed);
  TrainSummary summary;
  if (resume) {
    const std::vector<fs::path> existing = ListCheckpoints(checkpoints);
    if (existing.empty())
      throw InvalidArgument(run_dir + ": --resume but no checkpoint in " + checkpoints.string());
    trainer.LoadCheckpoint(existing.back().string());
    if (writer) {
      TruncateLog(run / "train_log.csv", trainer.step());
      TruncateLog(run / "val_log.csv", trainer.step());
      std::fprintf(stderr, "train: resumed from %s (step %lld)\n", existing.back().string().c_str(),
                   static_cast<long long>(trainer.step()));
    }
  }
  if (writer) {
    nlohmann::json o = options.ToJson();
    o["data"] = data_dir;
    o["world_size"] = distributed ? distributed->world_size() : 1;
    AtomicWrite((run / "options.json").string(),
                [&](std::ostream& out) { out << o.dump(1) << "\n"; });
    if (!val_source && options.validate_every > 0) {
      std::fprintf(stderr, "train: no validation split in %s: validation skipped\n",
                   data_dir.c_str());
    }
  }
  summary.first_step = trainer.step();
  // The best validation IoU so far (restored from best_model.pt when resuming).
  double best_iou = -1;
  if (resume && fs::exists(run / "best_model.pt")) {
    const nlohmann::json meta = net::LoadGenerator((run / "best_model.pt").string()).meta;
    if (meta.contains("validation")) best_iou = meta["validation"].value("iou", -1.0);
  }
  LoaderOptions lo;
  lo.batch_size = options.batch_size;
  lo.workers = options.loader_workers;
  lo.prefetch = options.prefetch;
  lo.seed = options.seed;
  lo.rank = rank;
  lo.world_size = distributed ? distributed->world_size() : 1;
  BatchLoader loader(lo, train_source, trainer.step());

  g_stop_requested = false;
  auto old_int = std::signal(SIGINT, HandleStopSignal);
  auto old_term = std::signal(SIGTERM, HandleStopSignal);
  Progress progress("train", options.iterations - trainer.step(), options.quiet || !writer);
  const auto start = std::chrono::steady_clock::now();
  // Model files carry how their data's orientation maps were made (dataset/samples.h
  // OrientRecipe), so reconstruct computes a photo's maps the same way.
  const nlohmann::json orient =
      ToJson(data_dir.empty() ? OrientRecipe() : ReadManifest(data_dir).orient);
  auto model_meta = [&]() {
    return nlohmann::json{{"step", trainer.step()},
                          {"data", data_dir},
                          {"options", options.ToJson()},
                          {"orient", orient}};
  };
  auto save = [&]() {
    if (!writer) return;
    const fs::path path = checkpoints / CheckpointName(trainer.step());
    trainer.SaveCheckpoint(path.string());
    nlohmann::json meta = model_meta();
    if (!summary.last_validation.is_null()) meta["validation"] = summary.last_validation;
    net::SaveGenerator((run / "model.pt").string(), trainer.generator(), meta);
    summary.checkpoint = path.string();
    std::vector<fs::path> all = ListCheckpoints(checkpoints);
    for (size_t i = 0; i + options.keep_checkpoints < all.size(); ++i) fs::remove(all[i]);
  };
  try {
    while (trainer.step() < options.iterations) {
      if (distributed) {
        // All ranks stop together: any rank's request counts.
        std::vector<torch::Tensor> flag = {torch::tensor({g_stop_requested ? 1.0f : 0.0f})};
        distributed->AllReduceMean(flag);
        if (flag[0].item<float>() > 0) g_stop_requested = true;
      }
      if (g_stop_requested) {
        summary.interrupted = true;
        break;
      }
      const Batch batch = loader.Next();
      const StepResult r = trainer.Step(batch);
      progress.Advance();
      char status[160];
      std::snprintf(status, sizeof(status),
                    "D %.4g (W %.4g GP %.3g) G %.4g (content %.4g style %.4g)", r.loss_d,
                    r.wasserstein, r.gradient_penalty, r.loss_g, r.content, r.style);
      progress.SetStatus(status);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (writer && (r.step % options.log_every == 0 || r.step == options.iterations)) {
        char line[256];
        std::snprintf(line, sizeof(line), "%lld,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.3f",
                      static_cast<long long>(r.step), r.loss_d, r.wasserstein, r.gradient_penalty,
                      r.loss_g, r.content, r.style, seconds);
        AppendLine(run / "train_log.csv",
                   "step,loss_d,wasserstein,gradient_penalty,loss_g,content,style,seconds", line);
      }
      if (writer && val_source && options.validate_every > 0 &&
          r.step % options.validate_every == 0) {
        summary.last_validation = Validate(trainer.generator(), *val_source,
                                           options.validation_samples, trainer.device());
        char line[256];
        const nlohmann::json& v = summary.last_validation;
        std::snprintf(
            line, sizeof(line), "%lld,%.5f,%.5f,%.5f,%.3f,%.3f", static_cast<long long>(r.step),
            v["iou"].get<double>(), v["precision"].get<double>(), v["recall"].get<double>(),
            v["directed_angle_deg"].get<double>(), v["undirected_angle_deg"].get<double>());
        AppendLine(run / "val_log.csv",
                   "step,iou,precision,recall,directed_angle_deg,undirected_angle_deg", line);
        if (v["iou"].get<double>() > best_iou) {
          best_iou = v["iou"].get<double>();
          nlohmann::json meta = model_meta();
          meta["validation"] = v;
          net::SaveGenerator((run / "best_model.pt").string(), trainer.generator(), meta);
        }
      }
      if (r.step % options.checkpoint_every == 0) save();
    }
  } catch (...) {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    throw;
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  progress.Finish();
  if (summary.checkpoint.empty() || trainer.step() % options.checkpoint_every != 0) save();
  summary.last_step = trainer.step();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hairgan::train
