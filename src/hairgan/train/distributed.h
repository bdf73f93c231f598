// Data-parallel training across processes and machines (DESIGN.md §9) with libtorch's c10d.
//
// Launched the torchrun way: every process gets MASTER_ADDR, MASTER_PORT, RANK, WORLD_SIZE (and
// LOCAL_RANK, the GPU index on its machine). Rank 0 hosts the rendezvous store (c10d::TCPStore).
// Backend: Gloo, which all-reduces CPU and CUDA tensors alike (an NCCL backend would be faster on
// multi-GPU machines; not built yet, since Debian's libtorch has no NCCL to test it). Each step
// every rank computes gradients on its own slice of the global batch; AllReduceMean averages them,
// so all ranks apply the same update and stay identical.
#pragma once

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

namespace hairgan::train {

class Distributed {
 public:
  virtual ~Distributed() = default;
  // nullptr when WORLD_SIZE is unset or 1 (single process). Throws InvalidArgument for missing or
  // malformed variables, naming them.
  static std::shared_ptr<Distributed> FromEnvironment();
  // Connects to the store at addr:port (rank 0 serves it).
  static std::shared_ptr<Distributed> Connect(const std::string& master_addr, int master_port,
                                              int rank, int world_size, int local_rank);

  virtual int rank() const = 0;
  virtual int world_size() const = 0;
  virtual int local_rank() const = 0;
  // In place: every tensor becomes the mean of its values over all ranks.
  virtual void AllReduceMean(std::vector<torch::Tensor>& tensors) = 0;
  // In place: every tensor takes rank `root`'s values.
  virtual void Broadcast(std::vector<torch::Tensor>& tensors, int root = 0) = 0;
  virtual void Barrier() = 0;
};

// Gradients of the parameters of `module` that have one.
std::vector<torch::Tensor> Gradients(torch::nn::Module& module);

}  // namespace hairgan::train
