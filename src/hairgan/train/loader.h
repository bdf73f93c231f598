// Batches of training samples for the trainer, with worker threads, shuffling and prefetch.
//
// The batch of step k is a pure function of (seed, k): epoch e = ⌊k·B / N⌋ visits the N samples in
// the permutation Shuffle(seed, e) — so a resumed run sees exactly the batches an uninterrupted run
// would, whatever the worker count. With data parallelism (rank r of R) the global batch of B·R
// samples is drawn and rank r takes its slice [r·B, (r+1)·B).
//
// Tensors: maps [B, 4, S, S] float32 in [0, 1]; volumes [B, 3, D, H, W] float32 (int8 ÷ 127).
#pragma once

#include <torch/torch.h>

#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hairgan/core/types.h"
#include "hairgan/dataset/samples.h"

namespace hairgan::train {

// Where samples come from.
class SampleSource {
 public:
  virtual ~SampleSource() = default;
  virtual int64_t size() const = 0;
  // Sample i: X [4, S, S] and Y [3, D, H, W]. Must be thread-safe.
  virtual void Load(int64_t index, Maps* x, Volume* y) const = 0;
  virtual std::string Name(int64_t index) const = 0;
};

// The samples of one split of a dataset folder (dataset/samples.h).
class DatasetSource : public SampleSource {
 public:
  // Throws InvalidArgument when the split is empty or the dataset's preset is not `preset`.
  DatasetSource(const std::string& dataset_dir, const std::string& split,
                const std::string& preset);
  int64_t size() const override { return static_cast<int64_t>(records_.size()); }
  void Load(int64_t index, Maps* x, Volume* y) const override;
  std::string Name(int64_t index) const override { return records_[index].id; }

 private:
  std::string dir_;
  std::vector<SampleRecord> records_;
};

// Random maps and volumes of a preset's shapes — only for tests and benchmarks.
class RandomSource : public SampleSource {
 public:
  RandomSource(const std::string& preset, int64_t count, uint64_t seed);
  int64_t size() const override { return count_; }
  void Load(int64_t index, Maps* x, Volume* y) const override;
  std::string Name(int64_t index) const override { return "random" + std::to_string(index); }

 private:
  int s_, d_, h_, w_;
  int64_t count_;
  uint64_t seed_;
};

// Indices of the global batch of `step`: batch_size samples out of n (see the header comment).
std::vector<int64_t> BatchIndices(int64_t step, int batch_size, int64_t n, uint64_t seed);

struct Batch {
  int64_t step = 0;
  torch::Tensor maps;     // [B, 4, S, S]
  torch::Tensor volumes;  // [B, 3, D, H, W]
  std::vector<std::string> names;
};

// Loads `samples` (given indices) into one batch.
Batch LoadBatch(const SampleSource& source, const std::vector<int64_t>& samples, int64_t step);

struct LoaderOptions {
  int batch_size = 4;  // per process
  int workers = 2;     // loader threads (≥ 1)
  int prefetch = 4;    // batches loaded ahead (≥ 1)
  uint64_t seed = 1;
  int rank = 0, world_size = 1;  // data parallelism
  void Check() const;
};

// Produces the batches of steps start, start+1, ... in order, loading ahead on worker threads.
class BatchLoader {
 public:
  BatchLoader(const LoaderOptions& options, std::shared_ptr<const SampleSource> source,
              int64_t start_step);
  ~BatchLoader();
  BatchLoader(const BatchLoader&) = delete;
  BatchLoader& operator=(const BatchLoader&) = delete;
  // The batch of the next step; rethrows a worker's loading error.
  Batch Next();

 private:
  void Work();

  LoaderOptions options_;
  std::shared_ptr<const SampleSource> source_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<int64_t, Batch> ready_;
  int64_t next_to_load_, next_to_return_;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace hairgan::train
