// The training state and its step (trainer.h Trainer): networks, Adam optimisers, one critic and
// one generator step, checkpoints. The run loop around it is in run_training.cc.
#include "hairgan/train/trainer.h"

#include <sstream>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/random.h"
#include "hairgan/net/model_file.h"

namespace hairgan::train {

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
          {"seed", seed},
          {"init_generator", init_generator}};
}

namespace {

// The training device. With CUDA, process `local_rank` of a machine (LOCAL_RANK, one process per
// GPU) takes GPU local_rank, so several processes on one machine do not share GPU 0.
torch::Device ChooseDevice(const std::string& device, int local_rank) {
  if (device == "cuda") {
    if (!torch::cuda::is_available()) {
      throw InvalidArgument(
          "--device cuda: no CUDA device is available (this libtorch was built without CUDA or "
          "sees no GPU); use --device cpu");
    }
    const int gpus = static_cast<int>(torch::cuda::device_count());
    if (local_rank < 0 || local_rank >= gpus) {
      throw InvalidArgument("--device cuda: LOCAL_RANK " + std::to_string(local_rank) +
                            " but this machine has " + std::to_string(gpus) + " CUDA device(s)");
    }
    return torch::Device(torch::kCUDA, static_cast<c10::DeviceIndex>(local_rank));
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
      device_(ChooseDevice(options.device, distributed ? distributed->local_rank() : 0)),
      distributed_(std::move(distributed)) {
  options_.Check();
  torch::manual_seed(options_.seed);
  generator_ = net::Generator(preset_);
  discriminator_ = net::Discriminator(preset_);
  if (!options_.init_generator.empty()) {
    const net::LoadedGenerator start = net::LoadGenerator(options_.init_generator);
    if (start.preset.name != preset_.name)
      throw InvalidArgument(options_.init_generator + " is a '" + start.preset.name +
                            "' generator; this run trains the '" + preset_.name + "' preset");
    torch::NoGradGuard no_grad;
    const auto from = start.generator->named_parameters();
    for (auto& p : generator_->named_parameters()) p.value().copy_(from[p.key()]);
  }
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

}  // namespace hairgan::train
