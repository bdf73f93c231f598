// One rank of the distributed test (trainer_test.cc, Distributed.TwoProcessesMatchOne): trains 3
// tiny-preset steps with a per-rank batch of 1 and writes its generator parameters to ARGV[1].RANK.
#include <cstdio>
#include <fstream>

#include "hairgan/train/test_support.h"

int main(int argc, char** argv) {
  using namespace hairgan::train;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_PREFIX (with MASTER_ADDR, MASTER_PORT, RANK, WORLD_SIZE)\n",
                 argv[0]);
    return 2;
  }
  try {
    at::set_num_threads(1);
    auto dist = Distributed::FromEnvironment();
    if (!dist) {
      std::fprintf(stderr, "WORLD_SIZE must be > 1\n");
      return 2;
    }
    TrainOptions o = TinyTestOptions();
    o.batch_size = 1;
    Trainer trainer(o, dist);
    TrainSteps(trainer, std::make_shared<RandomSource>("tiny", 4, 9), dist->rank(),
               dist->world_size(), 1, 3);
    const std::vector<float> p = FlattenParameters(trainer.generator());
    std::ofstream f(std::string(argv[1]) + "." + std::to_string(dist->rank()), std::ios::binary);
    f.write(reinterpret_cast<const char*>(p.data()),
            static_cast<std::streamsize>(p.size() * sizeof(float)));
    return f ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "worker: %s\n", e.what());
    return 1;
  }
}
