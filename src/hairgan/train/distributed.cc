#include "hairgan/train/distributed.h"

#include <chrono>
#include <cstdlib>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include "hairgan/core/errors.h"

namespace hairgan::train {

namespace {

class GlooDistributed : public Distributed {
 public:
  GlooDistributed(const std::string& addr, int port, int rank, int world, int local_rank)
      : rank_(rank), world_(world), local_rank_(local_rank) {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<uint16_t>(port);
    store_options.isServer = rank == 0;
    store_options.numWorkers = world;
    store_options.waitWorkers = true;
    store_options.timeout = std::chrono::seconds(300);
    auto store = c10::make_intrusive<c10d::TCPStore>(addr, store_options);
    auto options = c10d::ProcessGroupGloo::Options::create();
    options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    group_ = c10::make_intrusive<c10d::ProcessGroupGloo>(store, rank, world, options);
  }
  int rank() const override { return rank_; }
  int world_size() const override { return world_; }
  int local_rank() const override { return local_rank_; }

  void AllReduceMean(std::vector<torch::Tensor>& tensors) override {
    if (tensors.empty()) return;
    // One flat buffer: one collective per step instead of one per parameter.
    std::vector<torch::Tensor> flat = {torch::cat(FlattenAll(tensors))};
    group_->allreduce(flat)->wait();
    flat[0].div_(world_);
    int64_t offset = 0;
    for (torch::Tensor& t : tensors) {
      const int64_t n = t.numel();
      t.copy_(flat[0].narrow(0, offset, n).view_as(t));
      offset += n;
    }
  }

  void Broadcast(std::vector<torch::Tensor>& tensors, int root) override {
    if (tensors.empty()) return;
    std::vector<torch::Tensor> flat = {torch::cat(FlattenAll(tensors))};
    c10d::BroadcastOptions options;
    options.rootRank = root;
    group_->broadcast(flat, options)->wait();
    int64_t offset = 0;
    for (torch::Tensor& t : tensors) {
      const int64_t n = t.numel();
      t.copy_(flat[0].narrow(0, offset, n).view_as(t));
      offset += n;
    }
  }

  void Barrier() override { group_->barrier()->wait(); }

 private:
  static std::vector<torch::Tensor> FlattenAll(const std::vector<torch::Tensor>& tensors) {
    std::vector<torch::Tensor> parts;
    parts.reserve(tensors.size());
    for (const torch::Tensor& t : tensors) parts.push_back(t.detach().reshape({-1}));
    return parts;
  }

  int rank_, world_, local_rank_;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group_;
};

int EnvInt(const char* name, bool required, int fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') {
    if (required)
      throw InvalidArgument(std::string("distributed training needs the environment variable ") +
                            name);
    return fallback;
  }
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  if (*end != '\0' || x < 0) {
    throw InvalidArgument(std::string("environment variable ") + name + "='" + v +
                          "' is not a non-negative integer");
  }
  return static_cast<int>(x);
}

}  // namespace

std::shared_ptr<Distributed> Distributed::FromEnvironment() {
  const int world = EnvInt("WORLD_SIZE", false, 1);
  if (world <= 1) return nullptr;
  const char* addr = std::getenv("MASTER_ADDR");
  if (addr == nullptr || *addr == '\0') {
    throw InvalidArgument("distributed training needs the environment variable MASTER_ADDR");
  }
  const int rank = EnvInt("RANK", true, 0);
  const int port = EnvInt("MASTER_PORT", true, 0);
  const int local_rank = EnvInt("LOCAL_RANK", false, 0);
  CheckArgument(rank < world, "RANK must be < WORLD_SIZE");
  return Connect(addr, port, rank, world, local_rank);
}

std::shared_ptr<Distributed> Distributed::Connect(const std::string& addr, int port, int rank,
                                                  int world, int local_rank) {
  CheckArgument(port > 0 && port < 65536, "MASTER_PORT must be in 1..65535");
  return std::make_shared<GlooDistributed>(addr, port, rank, world, local_rank);
}

std::vector<torch::Tensor> Gradients(torch::nn::Module& module) {
  std::vector<torch::Tensor> grads;
  for (torch::Tensor& p : module.parameters()) {
    if (p.grad().defined()) grads.push_back(p.mutable_grad());
  }
  return grads;
}

}  // namespace hairgan::train
