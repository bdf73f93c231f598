// A TF.js graph model with one image input, behind an interface free of libtorch types, for the
// layers above net/ (the photo layer's person matte): they include this header, not torch.
//
// Images are core `Image`s (interleaved channels, row 0 at the top, float samples): the model's
// input [1, H, W, C] (NHWC) is one H × W image of C channels, each output [1, H', W', C'] one
// H' × W' image of C' channels. The graph itself is net/tfjs_graph.h's TfjsGraphModel.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan::net {

class TfjsGraphModel;

class TfjsImageModel {
 public:
  // TfjsGraphModel::Load's errors (IoError, FormatError naming the file); FormatError when the
  // Placeholder is not [1 or −1, H, W, C] with H, W, C > 0.
  static TfjsImageModel Load(const std::string& json_path);

  // Runs the graph on `image` (input_width() × input_height() × input_channels(), else
  // InvalidArgument naming both sizes) and returns its outputs in TfjsGraphModel::output_names()
  // order. FormatError (naming the file) for an output that is not [1, H', W', C'], and the graph's
  // run-time errors. Threads: `threads` libtorch threads (0 = ThreadCount(); TfjsGraphModel::Run).
  std::vector<Image> Run(const Image& image, int threads = 0) const;

  int input_width() const { return width_; }
  int input_height() const { return height_; }
  int input_channels() const { return channels_; }
  const std::string& path() const { return path_; }
  int output_count() const;  // outputs Run returns
  const TfjsGraphModel& graph() const { return *graph_; }

 private:
  std::shared_ptr<const TfjsGraphModel> graph_;
  std::string path_;
  int width_ = 0, height_ = 0, channels_ = 0;
};

}  // namespace hairgan::net
