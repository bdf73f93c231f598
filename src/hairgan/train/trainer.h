// Hair-GANs training (paper §5.3, DESIGN.md §6, §9).
//
// One step = one critic (D) step then one generator (G) step (TTUR, no 5:1 schedule):
//   Ỹ = G(X)
//   D: minimise E[D(Ỹ)] − E[D(Y)] + λ·GP   (Ỹ detached; ε of the GP drawn per sample)
//   G: minimise α Σ content + β Σ style on the features of the just-updated D (same Ỹ)
// Adam β1 = 0, β2 = 0.9; lr_D = 3e−4, lr_G = 1e−4; batch 4 (per process).
//
// Determinism: module initialisation uses torch's generator seeded with `seed`; every later random
// draw (batch order, ε) is a pure function of (seed, step), so a run resumed from a checkpoint
// continues bit-exactly on the CPU with the same thread count.
//
// Checkpoints (RUN/checkpoints/step_NNNNNNNN.pt, torch::serialize archives written atomically):
// G and D parameters, both Adam states, the step, the options; the newest `keep_checkpoints` are
// kept. RUN/model.pt is the generator as a model file (net/model_file.h) after every checkpoint.
// Logs: RUN/train_log.csv (step, losses, seconds) and RUN/val_log.csv (validation metrics).
//
// Files: Trainer (the state and its step, checkpoints) is in trainer.cc; Validate and RunTraining
// (the run loop: loader, logs, validation, checkpoints, resume, stop signal) in run_training.cc.
#pragma once

#include <torch/torch.h>

#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "hairgan/core/model_space.h"
#include "hairgan/net/networks.h"
#include "hairgan/train/distributed.h"
#include "hairgan/train/loader.h"
#include "hairgan/train/losses.h"

namespace hairgan::train {

struct TrainOptions {
  std::string preset = "cpu";       // network size (DESIGN.md §4); must match the dataset's
  int64_t iterations = 10000;       // total generator steps of the run (a resumed run counts on)
  int batch_size = 4;               // samples per step per process
  std::string device = "cpu";       // "cpu" or "cuda" (fails at once when CUDA is unavailable)
  double lr_d = 3e-4, lr_g = 1e-4;  // Adam learning rates of D and G
  double beta1 = 0.0, beta2 = 0.9;  // Adam betas
  LossOptions losses;
  uint64_t seed = 1;  // module initialisation, batch order, ε
  // "" = the generator starts from the seeded initialisation; else a generator model file of the
  // same preset (net/model_file.h) whose weights it starts from (fine-tuning a trained model on
  // new data; the critic and both optimisers still start fresh). A checkpoint (--resume) wins.
  std::string init_generator;
  int log_every = 10;           // steps between rows of train_log.csv
  int validate_every = 500;     // steps between validations (0: never)
  int validation_samples = 16;  // val samples used per validation (≤ the split's size)
  int checkpoint_every = 500;   // steps between checkpoints (a final one is always written)
  int keep_checkpoints = 3;     // newest checkpoints kept
  int loader_workers = 2, prefetch = 4;
  bool quiet = false;  // no progress bar
  void Check() const;
  nlohmann::json ToJson() const;
};

struct StepResult {
  int64_t step = 0;  // the step just completed (1-based count of steps done)
  double loss_d = 0, wasserstein = 0, gradient_penalty = 0;
  double loss_g = 0, content = 0, style = 0;
};

// The state of a run: networks, optimisers, step. Not copyable.
class Trainer {
 public:
  // Builds fresh networks (seeded). `distributed` may be null (single process).
  Trainer(const TrainOptions& options, std::shared_ptr<Distributed> distributed = nullptr);

  // One D step and one G step on a batch (moved to the device here).
  StepResult Step(const Batch& batch);

  // Saves / restores everything needed to continue exactly.
  void SaveCheckpoint(const std::string& path) const;
  void LoadCheckpoint(const std::string& path);

  int64_t step() const { return step_; }
  const Preset& preset() const { return preset_; }
  net::Generator& generator() { return generator_; }
  net::Discriminator& discriminator() { return discriminator_; }
  torch::Device device() const { return device_; }

 private:
  TrainOptions options_;
  Preset preset_;
  torch::Device device_;
  std::shared_ptr<Distributed> distributed_;
  net::Generator generator_{nullptr};
  net::Discriminator discriminator_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_g_, optimizer_d_;
  int64_t step_ = 0;
};

// Validation: generator predictions on up to `max_samples` samples of `source` → averaged
// volume metrics (eval/volume_metrics.h) as JSON {"iou", "precision", "recall",
// "directed_angle_deg", "undirected_angle_deg", "samples"}.
nlohmann::json Validate(net::Generator& generator, const SampleSource& source, int max_samples,
                        torch::Device device);

// Set by SIGINT/SIGTERM while RunTraining runs: the loop saves a checkpoint and returns.
extern std::atomic<bool> g_stop_requested;

struct TrainSummary {
  int64_t first_step = 0, last_step = 0;
  double seconds = 0;
  bool interrupted = false;
  std::string checkpoint;  // newest checkpoint written
  nlohmann::json last_validation;
};

// The whole run: loads train (and val) samples of `data_dir`, writes into `run_dir` (logs,
// checkpoints, model.pt = the newest generator, best_model.pt = the generator of the best
// validation IoU so far, options.json); `resume` continues from the newest checkpoint there (and
// keeps the best validation IoU of best_model.pt) with the learning rates of `options` (equal to
// the checkpoint's run, it continues exactly; lower, it fine-tunes).
TrainSummary RunTraining(const TrainOptions& options, const std::string& data_dir,
                         const std::string& run_dir, bool resume,
                         std::shared_ptr<const SampleSource> train_source = nullptr,
                         std::shared_ptr<const SampleSource> val_source = nullptr);

}  // namespace hairgan::train
