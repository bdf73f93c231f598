// Helpers shared by the train tests and the distributed test worker (not part of the library).
#pragma once

#include <memory>
#include <vector>

#include "hairgan/train/trainer.h"

namespace hairgan::train {

// All generator parameters, flattened in registration order.
inline std::vector<float> FlattenParameters(net::Generator& g) {
  std::vector<float> out;
  for (const torch::Tensor& p : g->parameters()) {
    const torch::Tensor c = p.detach().to(torch::kCPU).contiguous().reshape({-1});
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return out;
}

// `steps` training steps on the batches of (rank, world) from step 0.
inline void TrainSteps(Trainer& trainer, std::shared_ptr<const SampleSource> source, int rank,
                       int world, int batch, int steps) {
  LoaderOptions lo;
  lo.batch_size = batch;
  lo.workers = 1;
  lo.rank = rank;
  lo.world_size = world;
  BatchLoader loader(lo, source, 0);
  for (int i = 0; i < steps; ++i) trainer.Step(loader.Next());
}

// The tiny-preset options the tests share.
inline TrainOptions TinyTestOptions() {
  TrainOptions o;
  o.preset = "tiny";
  o.batch_size = 2;
  o.quiet = true;
  o.validate_every = 0;
  o.loader_workers = 1;
  o.prefetch = 2;
  return o;
}

}  // namespace hairgan::train
