// hairgan train: Hair-GANs training on a dataset folder (train/trainer.h).
#include <torch/torch.h>

#include <cstdio>

#include "hairgan/cli/commands.h"
#include "hairgan/core/progress.h"
#include "hairgan/train/trainer.h"

namespace hairgan::cli {

void AddTrainCommand(CLI::App& app) {
  auto o = std::make_shared<train::TrainOptions>();
  auto data = std::make_shared<std::string>();
  auto run = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Train the generator and critic (WGAN-GP + content/style losses) on a dataset written by "
      "`hairgan dataset`. Writes RUN/model.pt, checkpoints and CSV logs; Ctrl-C saves a "
      "checkpoint. "
      "Data-parallel when started the torchrun way (MASTER_ADDR, MASTER_PORT, RANK, WORLD_SIZE).");
  cmd->add_option("--data", *data, "Dataset folder (with manifest.json)")->required();
  cmd->add_option("-o,--output", *run, "Run folder (created)")->required();
  cmd->add_option("--preset", o->preset, "Network preset: paper, cpu, tiny (must match the data)")
      ->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "Total generator steps of the run")
      ->capture_default_str();
  cmd->add_option("--batch", o->batch_size, "Samples per step (per process)")
      ->capture_default_str();
  cmd->add_option("--device", o->device, "cpu or cuda")->capture_default_str();
  cmd->add_flag("--resume", *resume,
                "Continue from the newest checkpoint in the run folder (with the --lr-d/--lr-g "
                "given now: lower ones fine-tune)");
  cmd->add_option("--init-generator", o->init_generator,
                  "Start the generator from this model file of the same preset (fine-tuning; the "
                  "critic starts fresh)");
  cmd->add_option("--lr-d", o->lr_d, "Critic learning rate (Adam)")->capture_default_str();
  cmd->add_option("--lr-g", o->lr_g, "Generator learning rate (Adam)")->capture_default_str();
  cmd->add_option("--lambda-gp", o->losses.lambda_gp, "Gradient-penalty weight")
      ->capture_default_str();
  cmd->add_option("--alpha", o->losses.alpha, "Content-loss weight")->capture_default_str();
  cmd->add_option("--beta", o->losses.beta, "Style-loss weight")->capture_default_str();
  cmd->add_option("--adversarial", o->losses.adversarial,
                  "Weight of the optional -E[D(G(X))] term (0 = off, as in the paper's code)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of initialisation, batch order and GP mixing")
      ->capture_default_str();
  cmd->add_option("--log-every", o->log_every, "Steps between train_log.csv rows")
      ->capture_default_str();
  cmd->add_option("--validate-every", o->validate_every, "Steps between validations (0 = never)")
      ->capture_default_str();
  cmd->add_option("--validation-samples", o->validation_samples, "Val samples per validation")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "Steps between checkpoints")
      ->capture_default_str();
  cmd->add_option("--keep-checkpoints", o->keep_checkpoints, "Newest checkpoints kept")
      ->capture_default_str();
  cmd->add_option("--loader-workers", o->loader_workers, "Sample-loading threads")
      ->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o, data, run, resume]() {
    const train::TrainSummary s = train::RunTraining(*o, *data, *run, *resume);
    std::printf("%s at step %lld after %s (%lld steps this run)\n",
                s.interrupted ? "interrupted; checkpoint saved" : "done",
                static_cast<long long>(s.last_step), FormatDuration(s.seconds).c_str(),
                static_cast<long long>(s.last_step - s.first_step));
    std::printf("model: %s/model.pt\ncheckpoint: %s\n", run->c_str(), s.checkpoint.c_str());
    if (!s.last_validation.is_null())
      std::printf("validation: %s\n", s.last_validation.dump().c_str());
  });
}

}  // namespace hairgan::cli
