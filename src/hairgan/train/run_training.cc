// The training run (trainer.h RunTraining, Validate): the loop around Trainer::Step, with the
// loader, logs, validation, checkpoints, resume and the stop signal.
#include <torch/torch.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/progress.h"
#include "hairgan/core/stopwatch.h"
#include "hairgan/core/threads.h"
#include "hairgan/dataset/samples.h"
#include "hairgan/eval/volume_metrics.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/model_file.h"
#include "hairgan/train/trainer.h"

namespace hairgan::train {

namespace fs = std::filesystem;

std::atomic<bool> g_stop_requested{false};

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
  const Stopwatch stopwatch;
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
      const double seconds = stopwatch.Seconds();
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
  summary.seconds = stopwatch.Seconds();
  return summary;
}

}  // namespace hairgan::train
