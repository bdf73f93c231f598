#include "hairgan/train/loader.h"

#include <cstring>
#include <numeric>

#include "hairgan/core/errors.h"
#include "hairgan/core/model_space.h"
#include "hairgan/core/random.h"

namespace hairgan::train {

DatasetSource::DatasetSource(const std::string& dir, const std::string& split,
                             const std::string& preset)
    : dir_(dir) {
  const DatasetManifest m = ReadManifest(dir);
  CheckArgument(m.preset == preset, dir + ": dataset preset is '" + m.preset +
                                        "' but the model preset is '" + preset + "'");
  records_ = m.Split(split);
  CheckArgument(!records_.empty(), dir + ": the '" + split + "' split has no samples");
}

void DatasetSource::Load(int64_t index, Maps* x, Volume* y) const {
  *x = ReadSampleX(dir_, records_[index]);
  *y = ReadSampleY(dir_, records_[index]);
}

RandomSource::RandomSource(const std::string& preset, int64_t count, uint64_t seed)
    : count_(count), seed_(seed) {
  const Preset& p = GetPreset(preset);
  s_ = p.image_size;
  d_ = p.depth;
  h_ = p.height;
  w_ = p.width;
}

void RandomSource::Load(int64_t index, Maps* x, Volume* y) const {
  Rng rng = Rng::ForTask(seed_, static_cast<uint64_t>(index));
  *x = Maps(4, s_, s_);
  for (float& v : x->data) v = static_cast<float>(rng.Uniform());
  *y = Volume(3, d_, h_, w_);
  for (int d = 0; d < d_; ++d) {
    for (int h = 0; h < h_; ++h) {
      for (int w = 0; w < w_; ++w) {
        if (!rng.Bernoulli(0.3)) continue;
        const Eigen::Vector3d u = rng.UnitVector();
        for (int c = 0; c < 3; ++c) y->at(c, d, h, w) = static_cast<float>(u[c]);
      }
    }
  }
}

std::vector<int64_t> BatchIndices(int64_t step, int batch_size, int64_t n, uint64_t seed) {
  CheckArgument(n > 0, "no samples to draw batches from");
  std::vector<int64_t> out;
  out.reserve(batch_size);
  int64_t cached_epoch = -1;
  std::vector<int64_t> perm;
  for (int i = 0; i < batch_size; ++i) {
    const int64_t global = step * batch_size + i;
    const int64_t epoch = global / n;
    if (epoch != cached_epoch) {
      perm.resize(n);
      std::iota(perm.begin(), perm.end(), 0);
      Rng rng = Rng::ForTask(seed, static_cast<uint64_t>(epoch));
      for (int64_t k = n - 1; k > 0; --k) {  // Fisher–Yates
        const int64_t j = static_cast<int64_t>(rng.Uniform() * (k + 1)) % (k + 1);
        std::swap(perm[k], perm[j]);
      }
      cached_epoch = epoch;
    }
    out.push_back(perm[global % n]);
  }
  return out;
}

Batch LoadBatch(const SampleSource& source, const std::vector<int64_t>& samples, int64_t step) {
  Batch batch;
  batch.step = step;
  const int64_t b = static_cast<int64_t>(samples.size());
  for (int64_t i = 0; i < b; ++i) {
    Maps x;
    Volume y;
    source.Load(samples[i], &x, &y);
    if (i == 0) {
      batch.maps = torch::empty({b, x.channels, x.height, x.width});
      batch.volumes = torch::empty({b, y.channels, y.depth, y.height, y.width});
    }
    CheckArgument(static_cast<int64_t>(x.data.size()) == batch.maps[i].numel() &&
                      static_cast<int64_t>(y.data.size()) == batch.volumes[i].numel(),
                  "sample " + source.Name(samples[i]) + " has a different shape from the batch");
    std::memcpy(batch.maps[i].data_ptr<float>(), x.data.data(), x.data.size() * sizeof(float));
    std::memcpy(batch.volumes[i].data_ptr<float>(), y.data.data(), y.data.size() * sizeof(float));
    batch.names.push_back(source.Name(samples[i]));
  }
  return batch;
}

void LoaderOptions::Check() const {
  CheckArgument(batch_size >= 1, "batch size must be ≥ 1");
  CheckArgument(workers >= 1, "loader workers must be ≥ 1");
  CheckArgument(prefetch >= 1, "prefetch must be ≥ 1");
  CheckArgument(world_size >= 1 && rank >= 0 && rank < world_size, "bad rank / world size");
}

BatchLoader::BatchLoader(const LoaderOptions& options, std::shared_ptr<const SampleSource> source,
                         int64_t start_step)
    : options_(options),
      source_(std::move(source)),
      next_to_load_(start_step),
      next_to_return_(start_step) {
  options_.Check();
  for (int i = 0; i < options_.workers; ++i) workers_.emplace_back([this] { Work(); });
}

BatchLoader::~BatchLoader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void BatchLoader::Work() {
  while (true) {
    int64_t step;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(
          lock, [&] { return stopping_ || next_to_load_ < next_to_return_ + options_.prefetch; });
      if (stopping_) return;
      step = next_to_load_++;
    }
    Batch batch;
    try {
      const int global = options_.batch_size * options_.world_size;
      const std::vector<int64_t> all = BatchIndices(step, global, source_->size(), options_.seed);
      const std::vector<int64_t> mine(all.begin() + options_.rank * options_.batch_size,
                                      all.begin() + (options_.rank + 1) * options_.batch_size);
      batch = LoadBatch(*source_, mine, step);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.emplace(step, std::move(batch));
    }
    changed_.notify_all();
  }
}

Batch BatchLoader::Next() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || ready_.count(next_to_return_) > 0; });
  if (error_) std::rethrow_exception(error_);
  Batch batch = std::move(ready_[next_to_return_]);
  ready_.erase(next_to_return_);
  ++next_to_return_;
  lock.unlock();
  changed_.notify_all();
  return batch;
}

}  // namespace hairgan::train
