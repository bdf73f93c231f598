#include "hairgan/net/tfjs_image_model.h"

#include <algorithm>

#include "hairgan/core/errors.h"
#include "hairgan/net/tfjs_graph.h"

namespace hairgan::net {

TfjsImageModel TfjsImageModel::Load(const std::string& json_path) {
  auto graph = std::make_shared<TfjsGraphModel>(TfjsGraphModel::Load(json_path));
  const std::vector<int64_t>& shape = graph->input_shape();
  if (shape.size() != 4 || (shape[0] != 1 && shape[0] != -1) || shape[1] <= 0 || shape[2] <= 0 ||
      shape[3] <= 0)
    throw FormatError(
        json_path, -1,
        "input '" + graph->input_name() + "' is not an image [1, H, W, C] with fixed H, W and C");
  TfjsImageModel model;
  model.height_ = static_cast<int>(shape[1]);
  model.width_ = static_cast<int>(shape[2]);
  model.channels_ = static_cast<int>(shape[3]);
  model.path_ = json_path;
  model.graph_ = std::move(graph);
  return model;
}

int TfjsImageModel::output_count() const { return static_cast<int>(graph_->output_names().size()); }

std::vector<Image> TfjsImageModel::Run(const Image& image, int threads) const {
  CheckArgument(image.width == width_ && image.height == height_ && image.channels == channels_ &&
                    image.pixels.size() == static_cast<size_t>(width_) * height_ * channels_,
                path_ + ": the input image must be " + std::to_string(width_) + " x " +
                    std::to_string(height_) + " x " + std::to_string(channels_) + ", is " +
                    std::to_string(image.width) + " x " + std::to_string(image.height) + " x " +
                    std::to_string(image.channels));
  const torch::Tensor input = torch::from_blob(const_cast<float*>(image.pixels.data()),
                                               {1, height_, width_, channels_}, torch::kFloat);
  std::vector<Image> out;
  const std::vector<torch::Tensor> results = graph_->Run(input, threads);
  for (size_t i = 0; i < results.size(); ++i) {
    const torch::Tensor& t = results[i];
    if (t.dim() != 4 || t.size(0) != 1 || t.scalar_type() != torch::kFloat)
      throw FormatError(
          path_, -1,
          "output '" + graph_->output_names()[i] + "' is not a float32 image [1, H, W, C]");
    Image o(static_cast<int>(t.size(2)), static_cast<int>(t.size(1)), static_cast<int>(t.size(3)));
    std::copy_n(t.data_ptr<float>(), o.pixels.size(), o.pixels.data());  // contiguous NHWC
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace hairgan::net
