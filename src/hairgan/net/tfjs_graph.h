// A runner for TensorFlow.js graph models (`model.json` + weight shards), for the op subset of
// small image-segmentation networks such as MediaPipe's selfie segmentation.
//
// File format (the TF.js "graph-model" format, as written by tensorflowjs_converter):
//   model.json  {"format": "graph-model",
//                "modelTopology": {"node": [{"name", "op", "input": [...], "attr": {...}}, ...]},
//                "signature": {"inputs": {...}, "outputs": {"NAME:0": ...}}          (optional)
//                "weightsManifest": [{"paths": ["a.bin", ...],
//                                     "weights": [{"name", "shape", "dtype",
//                                                  "quantization": {...}?}, ...]}, ...]}
//   Each manifest group's files (relative to model.json's folder) are concatenated and hold the
//   group's weights back to back, in manifest order, little-endian, with no padding:
//     dtype float32 / int32: 4 bytes per element; bool: 1 byte;
//     quantization {"dtype": "float16"}: IEEE half floats (2 bytes), read as float32;
//     quantization {"dtype": "uint8" | "uint16", "min": m, "scale": s}: value = q·s + m
//       (rounded to the nearest integer for an int32 weight, as TF.js does).
//   Every Const node's value is the manifest weight of the same name.
//
// Ops: Placeholder (one), Const, Conv2D, DepthwiseConv2dNative, Conv2DBackpropInput, AvgPool,
// ResizeBilinear, Add, AddV2, AddN, Mul, Relu, Relu6, Sigmoid. TensorFlow semantics:
//   - data_format NHWC only (any other value is refused). Filters are [kh, kw, in, out]
//     (depthwise: [kh, kw, in, multiplier], output channel c·multiplier + m; transposed conv:
//     [kh, kw, result channels, input channels]). strides / dilations / ksize are [1, h, w, 1].
//   - padding VALID, SAME or EXPLICIT (explicit_paddings, convs only). SAME pads
//     total = max((ceil(H / s) − 1)·s + (k − 1)·d + 1 − H, 0) with total / 2 (rounded down) at the
//     top / left and the rest at the bottom / right (more at the bottom/right when odd).
//   - AvgPool with SAME averages over the window's pixels inside the image only (padding is not
//     counted).
//   - Conv2DBackpropInput(input_sizes, filter, out_backprop) is the gradient of Conv2D with respect
//     to its input: the result has the size input_sizes = [N, H, W, C] (an int32 const), the
//     padding and the check out_backprop size == Conv2D's output size are those of that Conv2D.
//   - ResizeBilinear(images, size = int32 [new_h, new_w]): source coordinate of output index i is
//     i·scale (legacy), (i + 0.5)·scale − 0.5 (half_pixel_centers), scale = in / out, or
//     i·(in − 1) / (out − 1) (align_corners); lower = max(floor(src), 0),
//     upper = min(ceil(src), in − 1), weight src − floor(src).
//   - Add / AddV2 / Mul broadcast NumPy-style (TF's rules), AddN sums N equal shapes, Relu6 clamps
//     to [0, 6].
// Node inputs "name:0" mean output 0 of "name" (only output 0 exists in this subset); control
// inputs ("^name") only order execution and are ignored.
//
// Execution: the nodes that the outputs need, in a topological order computed at load time (the
// file's order need not be one), on float32 CPU torch tensors with libtorch's functional ops.
// Tensors at the graph boundary are NHWC as in TF; inside, every 4-D activation is held as a
// logical-NCHW libtorch tensor (channels-last in memory) and constants are converted on use.
// An Add of a per-channel Const right after a conv whose value has no other use is folded into that
// conv's bias. Intermediate values are freed after their last use. Threads: Run's `threads`
// argument (0 = ThreadCount(), core/threads.h) is set with at::set_num_threads for the run and
// the previous count restored afterwards (libtorch's count is process-wide: concurrent Runs with
// different counts are still correct, only their speed is affected).
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hairgan::net {

// Reads the weights of a TF.js weights manifest (the "weightsManifest" array) whose shard paths
// are relative to `folder`; returns them by name, dequantised (float32 or int32 CPU
// tensors of the manifest shapes). `json_path` names the model file in error messages. Throws
// FormatError "<json_path>: ..." naming the weight or shard file: a missing shard, a shard shorter
// than its weights need ("truncated") or longer, an unknown dtype or quantisation, a uint8/uint16
// quantisation without min/scale, a malformed shape, a duplicate name.
std::map<std::string, torch::Tensor> ReadTfjsWeights(const nlohmann::json& manifest,
                                                     const std::string& folder,
                                                     const std::string& json_path);

// A loaded graph model: immutable after Load, so Run may be called from several threads.
class TfjsGraphModel {
 public:
  // Parses `json_path`, reads and dequantises the weights, checks every node (known op, inputs
  // that exist, attrs present and valid) and orders the nodes the outputs need.
  // Throws IoError when `json_path` cannot be read; FormatError naming `json_path` (and the node
  // "node 'NAME' (OP): ..." or weight at fault) for malformed JSON, an unknown op, a missing input
  // or weights entry, a Const whose stored shape differs from its manifest shape, a bad attr,
  // a cycle, no or several Placeholders, and ReadTfjsWeights' errors.
  static TfjsGraphModel Load(const std::string& json_path);

  // Runs the graph on `input` (float32, the Placeholder's rank; NHWC for an image model, e.g.
  // [1, 256, 256, 3]) and returns the outputs in output_names() order, float32 CPU tensors in TF
  // layout (NHWC for 4-D ones), contiguous. Throws InvalidArgument when `input`'s dtype, rank or a
  // dimension that the Placeholder fixes (> 0) differs; FormatError naming the file and node when
  // an op meets shapes it cannot combine (channel counts, broadcasting, the transposed conv's
  // sizes). Runs under InferenceMode, on `threads` libtorch threads (0 = ThreadCount(); > 0:
  // that many; see the header comment), else InvalidArgument.
  std::vector<torch::Tensor> Run(const torch::Tensor& input, int threads = 0) const;

  const std::string& path() const { return path_; }
  const std::string& input_name() const { return input_name_; }
  // The Placeholder's shape (−1 = any size), e.g. {1, 256, 256, 3}; empty when it has none.
  const std::vector<int64_t>& input_shape() const { return input_shape_; }
  // The signature's outputs (":0" stripped, in name order) or, without a signature, the nodes no
  // other node uses (in file order).
  const std::vector<std::string>& output_names() const { return output_names_; }
  // Number of nodes in the file, and of those executed (the outputs' ancestors, Consts included).
  int node_count() const { return node_count_; }
  int executed_node_count() const { return static_cast<int>(steps_.size()); }

  // Plan entries are defined in tfjs_graph.cc.
  struct Step;

 private:
  std::string path_;
  std::string input_name_;
  std::vector<int64_t> input_shape_;
  std::vector<std::string> output_names_;
  std::vector<int> output_slots_;
  int node_count_ = 0;
  std::vector<std::shared_ptr<const Step>> steps_;  // topological order
};

}  // namespace hairgan::net
