#include "hairgan/net/tfjs_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <unordered_map>

#include "hairgan/core/errors.h"
#include "hairgan/core/file_util.h"
#include "hairgan/core/threads.h"

namespace hairgan::net {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

enum class OpKind {
  kPlaceholder,
  kConst,
  kConv2D,
  kDepthwiseConv2D,
  kConv2DBackpropInput,
  kAvgPool,
  kResizeBilinear,
  kAdd,  // Add and AddV2
  kMul,
  kAddN,
  kRelu,
  kRelu6,
  kSigmoid,
  kForward,  // an Add folded into the conv before it: passes that conv's value on
};

const std::unordered_map<std::string, OpKind>& KnownOps() {
  static const std::unordered_map<std::string, OpKind> ops = {
      {"Placeholder", OpKind::kPlaceholder},
      {"Const", OpKind::kConst},
      {"Conv2D", OpKind::kConv2D},
      {"DepthwiseConv2dNative", OpKind::kDepthwiseConv2D},
      {"Conv2DBackpropInput", OpKind::kConv2DBackpropInput},
      {"AvgPool", OpKind::kAvgPool},
      {"ResizeBilinear", OpKind::kResizeBilinear},
      {"Add", OpKind::kAdd},
      {"AddV2", OpKind::kAdd},
      {"Mul", OpKind::kMul},
      {"AddN", OpKind::kAddN},
      {"Relu", OpKind::kRelu},
      {"Relu6", OpKind::kRelu6},
      {"Sigmoid", OpKind::kSigmoid},
  };
  return ops;
}

enum class Padding { kValid, kSame, kExplicit };

[[noreturn]] void ThrowNodeError(const std::string& path, const std::string& name,
                                 const std::string& op, const std::string& problem) {
  throw FormatError(path, -1, "node '" + name + "' (" + op + "): " + problem);
}

std::string ShapeString(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

std::string ShapeString(const torch::Tensor& t) { return ShapeString(t.sizes().vec()); }

// A JSON integer that protobuf's JSON mapping may have written as a string ("256").
int64_t JsonInt(const json& value) {
  if (value.is_number_integer()) return value.get<int64_t>();
  if (value.is_string()) {
    const std::string s = value.get<std::string>();
    size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used != s.size()) throw std::invalid_argument("not an integer: " + s);
    return v;
  }
  throw std::invalid_argument("not an integer: " + value.dump());
}

std::string Base64Decode(const std::string& in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  };
  std::string out;
  int bits = 0, buffer = 0;
  for (char c : in) {
    if (c == '=') break;
    const int v = value(c);
    if (v < 0) throw std::invalid_argument("not base64: " + in);
    buffer = (buffer << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buffer >> bits) & 0xFF));
    }
  }
  return out;
}

float HalfToFloat(uint16_t h) {
  const int sign = h >> 15, exponent = (h >> 10) & 0x1F, mantissa = h & 0x3FF;
  float v;
  if (exponent == 0) {
    v = std::ldexp(static_cast<float>(mantissa), -24);  // zero and subnormals
  } else if (exponent == 31) {
    v = mantissa ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  } else {
    v = std::ldexp(static_cast<float>(mantissa | 0x400), exponent - 25);
  }
  return sign ? -v : v;
}

// Pads of one spatial axis for a window of extent `k` (dilation applied) and stride `s`.
struct AxisPads {
  int64_t before = 0, after = 0;
};

AxisPads SamePads(int64_t size, int64_t k, int64_t s) {
  const int64_t out = (size + s - 1) / s;
  const int64_t total = std::max<int64_t>((out - 1) * s + k - size, 0);
  return {total / 2, total - total / 2};
}

// Output size of a window op (conv / pool) along one axis.
int64_t WindowOutputSize(int64_t size, int64_t k, int64_t s, const AxisPads& pads) {
  const int64_t padded = size + pads.before + pads.after;
  return padded < k ? 0 : (padded - k) / s + 1;
}

// A value during execution: `nchw` marks a 4-D activation held as logical NCHW; otherwise the
// tensor has its TF layout (constants, the size inputs).
struct Value {
  torch::Tensor tensor;
  bool nchw = false;
};

}  // namespace

struct TfjsGraphModel::Step {
  std::string name, op;
  OpKind kind = OpKind::kConst;
  std::vector<int> inputs;      // value slots (= step indices) of the data inputs
  std::vector<int> free_after;  // slots whose last use is this step
  // Window ops.
  int64_t stride_h = 1, stride_w = 1, dilation_h = 1, dilation_w = 1, kernel_h = 1, kernel_w = 1;
  Padding padding = Padding::kValid;
  std::array<int64_t, 4> explicit_pads{};  // top, bottom, left, right
  // ResizeBilinear.
  bool align_corners = false, half_pixel_centers = false;
  torch::Tensor constant;  // Const: the value (TF layout)
  torch::Tensor weight;    // convs whose filter is a Const: the filter in libtorch's layout
  torch::Tensor bias;      // convs: the per-channel Const of the Add that follows, folded in
};

std::map<std::string, torch::Tensor> ReadTfjsWeights(const json& manifest,
                                                     const std::string& folder,
                                                     const std::string& json_path) {
  auto fail = [&](const std::string& problem) { throw FormatError(json_path, -1, problem); };
  if (!manifest.is_array()) fail("weightsManifest is not an array");
  std::map<std::string, torch::Tensor> weights;
  for (size_t g = 0; g < manifest.size(); ++g) {
    const json& group = manifest[g];
    const std::string where = "weightsManifest[" + std::to_string(g) + "]";
    if (!group.is_object() || !group.contains("paths") || !group["paths"].is_array() ||
        !group.contains("weights") || !group["weights"].is_array())
      fail(where + " needs the arrays \"paths\" and \"weights\"");
    std::vector<uint8_t> bytes;
    std::string files;
    for (const json& p : group["paths"]) {
      if (!p.is_string()) fail(where + ": a path is not a string");
      const std::string file = (fs::path(folder) / p.get<std::string>()).string();
      files += (files.empty() ? "" : " + ") + file;
      if (!fs::is_regular_file(file)) fail("weights file " + file + " (" + where + ") not found");
      const std::vector<uint8_t> part = ReadFileBytes(file);
      bytes.insert(bytes.end(), part.begin(), part.end());
    }
    size_t offset = 0;
    for (const json& w : group["weights"]) {
      if (!w.is_object() || !w.contains("name") || !w["name"].is_string() || !w.contains("shape") ||
          !w["shape"].is_array() || !w.contains("dtype") || !w["dtype"].is_string())
        fail(where + ": a weight entry needs \"name\", \"shape\" and \"dtype\": " +
             w.dump().substr(0, 200));
      const std::string name = w["name"].get<std::string>();
      const std::string dtype = w["dtype"].get<std::string>();
      const std::string what = "weight '" + name + "'";
      std::vector<int64_t> shape;
      int64_t count = 1;
      for (const json& d : w["shape"]) {
        if (!d.is_number_integer() || d.get<int64_t>() < 0)
          fail(what + ": malformed shape " + w["shape"].dump());
        shape.push_back(d.get<int64_t>());
        count *= shape.back();
      }
      if (dtype != "float32" && dtype != "int32")
        fail(what + ": unsupported dtype '" + dtype + "' (float32 and int32 are)");
      std::string stored = dtype;
      double q_min = 0, q_scale = 1;
      if (w.contains("quantization") && !w["quantization"].is_null()) {
        const json& q = w["quantization"];
        if (!q.is_object() || !q.contains("dtype") || !q["dtype"].is_string())
          fail(what + ": malformed quantization " + q.dump());
        stored = q["dtype"].get<std::string>();
        if (stored == "uint8" || stored == "uint16") {
          if (!q.contains("min") || !q["min"].is_number() || !q.contains("scale") ||
              !q["scale"].is_number())
            fail(what + ": " + stored + " quantization needs numbers \"min\" and \"scale\"");
          q_min = q["min"].get<double>();
          q_scale = q["scale"].get<double>();
        } else if (stored != "float16") {
          fail(what + ": unsupported quantization dtype '" + stored +
               "' (uint8, uint16 and float16 are)");
        }
      }
      const size_t element = stored == "uint8"                             ? 1
                             : (stored == "uint16" || stored == "float16") ? 2
                                                                           : 4;
      const size_t need = static_cast<size_t>(count) * element;
      if (offset + need > bytes.size())
        fail("weights file " + files + " is truncated: " + what + " needs bytes " +
             std::to_string(offset) + ".." + std::to_string(offset + need) + " but there are " +
             std::to_string(bytes.size()));
      const uint8_t* src = bytes.data() + offset;
      torch::Tensor t = torch::empty(shape, dtype == "float32" ? torch::kFloat : torch::kInt);
      if (stored == dtype) {
        std::memcpy(t.data_ptr(), src, need);  // little-endian float32 / int32, as on x86
      } else if (stored == "float16") {
        if (dtype != "float32") fail(what + ": float16 quantization of a " + dtype + " weight");
        float* out = t.data_ptr<float>();
        for (int64_t i = 0; i < count; ++i) {
          uint16_t h;
          std::memcpy(&h, src + 2 * i, 2);
          out[i] = HalfToFloat(h);
        }
      } else {
        for (int64_t i = 0; i < count; ++i) {
          uint16_t qv = src[element * i];
          if (element == 2) std::memcpy(&qv, src + 2 * i, 2);
          const double v = qv * q_scale + q_min;
          if (dtype == "float32")
            t.data_ptr<float>()[i] = static_cast<float>(v);
          else
            t.data_ptr<int32_t>()[i] = static_cast<int32_t>(std::lround(v));
        }
      }
      offset += need;
      if (!weights.emplace(name, t).second) fail(what + " appears twice in the manifest");
    }
    if (offset != bytes.size())
      fail("weights file " + files + " holds " + std::to_string(bytes.size()) +
           " bytes, the manifest describes " + std::to_string(offset));
  }
  return weights;
}

namespace {

// Attribute readers for one node; they throw FormatError naming the file and node.
class NodeAttrs {
 public:
  NodeAttrs(const std::string& path, const std::string& name, const std::string& op,
            const json& attr)
      : path_(path), name_(name), op_(op), attr_(attr) {}

  [[noreturn]] void Fail(const std::string& problem) const {
    ThrowNodeError(path_, name_, op_, problem);
  }
  bool Has(const std::string& key) const { return attr_.is_object() && attr_.contains(key); }

  std::vector<int64_t> Ints(const std::string& key) const {
    if (!Has(key)) Fail("missing attr '" + key + "'");
    const json& a = attr_[key];
    std::vector<int64_t> out;
    try {
      if (!a.contains("list")) throw std::invalid_argument("no list");
      const json& list = a["list"];
      if (list.contains("i"))
        for (const json& v : list["i"]) out.push_back(JsonInt(v));
    } catch (const std::exception& e) {
      Fail("attr '" + key + "' is not a list of integers: " + a.dump());
    }
    return out;
  }

  std::string String(const std::string& key) const {
    if (!Has(key)) Fail("missing attr '" + key + "'");
    const json& a = attr_[key];
    if (!a.contains("s") || !a["s"].is_string()) Fail("attr '" + key + "' is not a string");
    try {
      return Base64Decode(a["s"].get<std::string>());
    } catch (const std::exception& e) {
      Fail("attr '" + key + "': " + e.what());
    }
  }

  bool Bool(const std::string& key, bool fallback) const {
    if (!Has(key)) return fallback;
    const json& a = attr_[key];
    if (!a.contains("b") || !a["b"].is_boolean()) Fail("attr '" + key + "' is not a bool");
    return a["b"].get<bool>();
  }

  // [1, h, w, 1] → (h, w); `fallback` when absent (and allow_missing).
  std::pair<int64_t, int64_t> Spatial(const std::string& key, bool allow_missing) const {
    if (!Has(key) && allow_missing) return {1, 1};
    const std::vector<int64_t> v = Ints(key);
    if (v.empty() && allow_missing) return {1, 1};
    if (v.size() != 4 || v[0] != 1 || v[3] != 1 || v[1] < 1 || v[2] < 1)
      Fail("attr '" + key + "' must be [1, h, w, 1] with h, w ≥ 1, is " + ShapeString(v));
    return {v[1], v[2]};
  }

  void RequireNhwc() const {
    if (!Has("data_format")) return;
    const std::string f = String("data_format");
    if (f != "NHWC") Fail("data_format '" + f + "' is not supported (NHWC is)");
  }

  Padding ReadPadding(bool allow_explicit, std::array<int64_t, 4>* pads) const {
    const std::string p = String("padding");
    if (p == "VALID") return Padding::kValid;
    if (p == "SAME") return Padding::kSame;
    if (p == "EXPLICIT" && allow_explicit) {
      const std::vector<int64_t> e = Ints("explicit_paddings");
      if (e.size() != 8 || e[0] || e[1] || e[6] || e[7] ||
          std::any_of(e.begin(), e.end(), [](int64_t v) { return v < 0; }))
        Fail("explicit_paddings must be [0, 0, top, bottom, left, right, 0, 0], is " +
             ShapeString(e));
      *pads = {e[2], e[3], e[4], e[5]};
      return Padding::kExplicit;
    }
    Fail("padding '" + p + "' is not supported (VALID, SAME" +
         std::string(allow_explicit ? ", EXPLICIT" : "") + " are)");
  }

 private:
  const std::string& path_;
  const std::string& name_;
  const std::string& op_;
  const json& attr_;
};

std::string DtypeName(const json& attr_dtype) {
  if (attr_dtype.is_object() && attr_dtype.contains("type") && attr_dtype["type"].is_string())
    return attr_dtype["type"].get<std::string>();
  return "";
}

// Conv2D / Conv2DBackpropInput filter [kh, kw, a, b] → libtorch [b, a, kh, kw]; depthwise
// [kh, kw, C, M] → [C·M, 1, kh, kw].
torch::Tensor TorchFilter(const torch::Tensor& tf_filter, bool depthwise) {
  if (!depthwise) return tf_filter.permute({3, 2, 0, 1}).contiguous();
  const int64_t kh = tf_filter.size(0), kw = tf_filter.size(1);
  return tf_filter.reshape({kh, kw, -1}).permute({2, 0, 1}).unsqueeze(1).contiguous();
}

torch::Tensor ToNchw(const Value& v) {
  if (v.nchw) return v.tensor;
  torch::Tensor t = v.tensor;
  if (t.dim() > 4) throw std::invalid_argument("rank " + std::to_string(t.dim()) + " > 4");
  std::vector<int64_t> shape(4 - t.dim(), 1);
  for (int64_t d : t.sizes()) shape.push_back(d);
  return t.reshape(shape).permute({0, 3, 1, 2});
}

torch::Tensor ToTfLayout(const Value& v) {
  return v.nchw ? v.tensor.permute({0, 2, 3, 1}).contiguous() : v.tensor.contiguous();
}

// Source indices and weights of one axis of TF's ResizeBilinear.
struct ResizeAxis {
  torch::Tensor lower, upper, weight;  // int64 [out], int64 [out], float [out]
};

ResizeAxis ResizeIndices(int64_t in, int64_t out, bool align_corners, bool half_pixel) {
  const float scale = (align_corners && out > 1) ? static_cast<float>(in - 1) / (out - 1)
                                                 : static_cast<float>(in) / out;
  ResizeAxis axis{torch::empty({out}, torch::kLong), torch::empty({out}, torch::kLong),
                  torch::empty({out}, torch::kFloat)};
  for (int64_t i = 0; i < out; ++i) {
    const float src =
        half_pixel ? (static_cast<float>(i) + 0.5f) * scale - 0.5f : static_cast<float>(i) * scale;
    const float floor_src = std::floor(src);
    axis.lower[i] = std::max<int64_t>(static_cast<int64_t>(floor_src), 0);
    axis.upper[i] = std::min<int64_t>(static_cast<int64_t>(std::ceil(src)), in - 1);
    axis.weight[i] = src - floor_src;
  }
  return axis;
}

std::array<int64_t, 4> WindowPads(const TfjsGraphModel::Step& s, int64_t h, int64_t w, int64_t kh,
                                  int64_t kw) {
  if (s.padding == Padding::kExplicit) return s.explicit_pads;
  if (s.padding == Padding::kValid) return {0, 0, 0, 0};
  const AxisPads ph = SamePads(h, kh, s.stride_h), pw = SamePads(w, kw, s.stride_w);
  return {ph.before, ph.after, pw.before, pw.after};
}

// Zero-pads [N, C, H, W] by pads = {top, bottom, left, right}.
torch::Tensor PadNchw(const torch::Tensor& x, const std::array<int64_t, 4>& pads) {
  if (pads == std::array<int64_t, 4>{0, 0, 0, 0}) return x;
  return torch::constant_pad_nd(x, {pads[2], pads[3], pads[0], pads[1]}, 0.0);
}

// The int32 vector of a size input (ResizeBilinear's size, Conv2DBackpropInput's input_sizes).
std::vector<int64_t> IntVector(const Value& v, size_t expected, const char* what) {
  const torch::Tensor& t = v.tensor;
  if (v.nchw || t.scalar_type() != torch::kInt || t.dim() != 1 ||
      t.size(0) != static_cast<int64_t>(expected))
    throw std::invalid_argument(std::string(what) + " must be an int32 vector of " +
                                std::to_string(expected) + " values, is " + ShapeString(t));
  std::vector<int64_t> out;
  const torch::Tensor c = t.contiguous();
  for (size_t i = 0; i < expected; ++i) out.push_back(c.data_ptr<int32_t>()[i]);
  return out;
}

Value Execute(const TfjsGraphModel::Step& s, const std::vector<Value>& values) {
  auto in = [&](size_t i) -> const Value& { return values[s.inputs[i]]; };
  auto fail = [&](const std::string& problem) -> void { throw std::invalid_argument(problem); };
  switch (s.kind) {
    case OpKind::kPlaceholder:
    case OpKind::kConst:
      break;  // set by Run
    case OpKind::kConv2D:
    case OpKind::kDepthwiseConv2D: {
      const bool depthwise = s.kind == OpKind::kDepthwiseConv2D;
      const torch::Tensor x = ToNchw(in(0));
      if (x.dim() != 4) fail("input is " + ShapeString(x) + ", not 4-D");
      const torch::Tensor& tf_filter = in(1).tensor;
      if (tf_filter.dim() != 4) fail("filter is " + ShapeString(tf_filter) + ", not 4-D");
      if (tf_filter.size(2) != x.size(1))
        fail("input has " + std::to_string(x.size(1)) + " channels, filter " +
             ShapeString(tf_filter) + " expects " + std::to_string(tf_filter.size(2)));
      const torch::Tensor w = s.weight.defined() ? s.weight : TorchFilter(tf_filter, depthwise);
      const int64_t kh = (tf_filter.size(0) - 1) * s.dilation_h + 1;
      const int64_t kw = (tf_filter.size(1) - 1) * s.dilation_w + 1;
      std::array<int64_t, 4> pads = WindowPads(s, x.size(2), x.size(3), kh, kw);
      if (x.size(2) + pads[0] + pads[1] < kh || x.size(3) + pads[2] + pads[3] < kw)
        fail("input " + ShapeString(x.sizes().vec()) + " (NCHW) is smaller than the filter");
      // libtorch pads symmetrically; uneven pads are applied first.
      torch::Tensor padded = x;
      std::vector<int64_t> sym = {0, 0};
      if (pads[0] == pads[1] && pads[2] == pads[3])
        sym = {pads[0], pads[2]};
      else
        padded = PadNchw(x, pads);
      return {torch::conv2d(padded, w, s.bias, {s.stride_h, s.stride_w}, sym,
                            {s.dilation_h, s.dilation_w}, depthwise ? x.size(1) : 1),
              true};
    }
    case OpKind::kConv2DBackpropInput: {
      const std::vector<int64_t> sizes = IntVector(in(0), 4, "input_sizes");
      const torch::Tensor& tf_filter = in(1).tensor;
      const torch::Tensor dy = ToNchw(in(2));
      if (tf_filter.dim() != 4) fail("filter is " + ShapeString(tf_filter) + ", not 4-D");
      if (dy.dim() != 4) fail("out_backprop is " + ShapeString(dy) + ", not 4-D");
      const int64_t n = sizes[0], h = sizes[1], w = sizes[2], c = sizes[3];
      if (n != dy.size(0) || c != tf_filter.size(2) || dy.size(1) != tf_filter.size(3))
        fail("input_sizes " + ShapeString(sizes) + ", filter " + ShapeString(tf_filter) +
             " and out_backprop " + ShapeString(dy.permute({0, 2, 3, 1}).sizes().vec()) +
             " (NHWC) do not fit together");
      const int64_t kh = (tf_filter.size(0) - 1) * s.dilation_h + 1;
      const int64_t kw = (tf_filter.size(1) - 1) * s.dilation_w + 1;
      const std::array<int64_t, 4> pads = WindowPads(s, h, w, kh, kw);
      const int64_t oh = WindowOutputSize(h, kh, s.stride_h, {pads[0], pads[1]});
      const int64_t ow = WindowOutputSize(w, kw, s.stride_w, {pads[2], pads[3]});
      if (oh != dy.size(2) || ow != dy.size(3))
        fail("out_backprop is " + std::to_string(dy.size(2)) + " × " + std::to_string(dy.size(3)) +
             ", but a Conv2D of the input_sizes " + ShapeString(sizes) + " gives " +
             std::to_string(oh) + " × " + std::to_string(ow));
      const torch::Tensor wt = s.weight.defined() ? s.weight : TorchFilter(tf_filter, false);
      torch::Tensor full = torch::conv_transpose2d(dy, wt, {}, {s.stride_h, s.stride_w}, 0, 0, 1,
                                                   {s.dilation_h, s.dilation_w});
      // full covers padded rows [0, (oh − 1)·s + kh); the result is rows [top, top + h).
      const int64_t extra_h = std::max<int64_t>(pads[0] + h - full.size(2), 0);
      const int64_t extra_w = std::max<int64_t>(pads[2] + w - full.size(3), 0);
      if (extra_h || extra_w) full = PadNchw(full, {0, extra_h, 0, extra_w});
      return {full.slice(2, pads[0], pads[0] + h).slice(3, pads[2], pads[2] + w), true};
    }
    case OpKind::kAvgPool: {
      const torch::Tensor x = ToNchw(in(0));
      if (x.dim() != 4) fail("input is " + ShapeString(x) + ", not 4-D");
      const std::array<int64_t, 4> pads =
          WindowPads(s, x.size(2), x.size(3), s.kernel_h, s.kernel_w);
      if (x.size(2) + pads[0] + pads[1] < s.kernel_h || x.size(3) + pads[2] + pads[3] < s.kernel_w)
        fail("input " + ShapeString(x.sizes().vec()) + " (NCHW) is smaller than the window");
      const torch::Tensor sum =
          torch::avg_pool2d(PadNchw(x, pads), {s.kernel_h, s.kernel_w}, {s.stride_h, s.stride_w});
      if (pads == std::array<int64_t, 4>{0, 0, 0, 0}) return {sum, true};
      // Share of each window inside the image: the average of the padded ones.
      const torch::Tensor inside =
          torch::avg_pool2d(PadNchw(torch::ones({1, 1, x.size(2), x.size(3)}), pads),
                            {s.kernel_h, s.kernel_w}, {s.stride_h, s.stride_w});
      return {sum / inside, true};
    }
    case OpKind::kResizeBilinear: {
      const torch::Tensor x = ToNchw(in(0));
      if (x.dim() != 4) fail("images is " + ShapeString(x) + ", not 4-D");
      const std::vector<int64_t> size = IntVector(in(1), 2, "size");
      if (size[0] < 1 || size[1] < 1) fail("size " + ShapeString(size) + " is not positive");
      const ResizeAxis ry =
          ResizeIndices(x.size(2), size[0], s.align_corners, s.half_pixel_centers);
      const ResizeAxis rx =
          ResizeIndices(x.size(3), size[1], s.align_corners, s.half_pixel_centers);
      const torch::Tensor top = x.index_select(2, ry.lower), bottom = x.index_select(2, ry.upper);
      const torch::Tensor rows = top + (bottom - top) * ry.weight.view({1, 1, -1, 1});
      const torch::Tensor left = rows.index_select(3, rx.lower),
                          right = rows.index_select(3, rx.upper);
      return {(left + (right - left) * rx.weight.view({1, 1, 1, -1}))
                  .contiguous(at::MemoryFormat::ChannelsLast),
              true};
    }
    case OpKind::kAdd:
    case OpKind::kMul: {
      const Value &a = in(0), &b = in(1);
      if (a.tensor.scalar_type() != b.tensor.scalar_type()) fail("operands have different dtypes");
      const bool nchw = a.nchw || b.nchw;
      const torch::Tensor ta = nchw ? ToNchw(a) : a.tensor, tb = nchw ? ToNchw(b) : b.tensor;
      return {s.kind == OpKind::kAdd ? ta + tb : ta * tb, nchw};
    }
    case OpKind::kAddN: {
      torch::Tensor sum = in(0).tensor;
      for (size_t i = 1; i < s.inputs.size(); ++i) {
        if (in(i).nchw != in(0).nchw || !in(i).tensor.sizes().equals(in(0).tensor.sizes()))
          fail("inputs 0 and " + std::to_string(i) + " differ in shape");
        sum = sum + in(i).tensor;
      }
      return {sum, in(0).nchw};
    }
    case OpKind::kRelu:
      return {torch::relu(in(0).tensor), in(0).nchw};
    case OpKind::kRelu6:
      return {torch::clamp(in(0).tensor, 0.0, 6.0), in(0).nchw};
    case OpKind::kSigmoid:
      return {torch::sigmoid(in(0).tensor), in(0).nchw};
    case OpKind::kForward:
      return in(0);
  }
  return {};
}

// Minimum and maximum data-input counts per op (−1 = any).
std::pair<int, int> InputCount(OpKind kind) {
  switch (kind) {
    case OpKind::kPlaceholder:
    case OpKind::kConst:
      return {0, 0};
    case OpKind::kConv2D:
    case OpKind::kDepthwiseConv2D:
    case OpKind::kResizeBilinear:
    case OpKind::kAdd:
    case OpKind::kMul:
      return {2, 2};
    case OpKind::kConv2DBackpropInput:
      return {3, 3};
    case OpKind::kAddN:
      return {1, -1};
    default:
      return {1, 1};
  }
}

}  // namespace

TfjsGraphModel TfjsGraphModel::Load(const std::string& json_path) {
  const std::vector<uint8_t> bytes = ReadFileBytes(json_path);
  json model;
  try {
    model = json::parse(bytes.begin(), bytes.end());
  } catch (const json::exception& e) {
    throw FormatError(json_path, -1, std::string("not valid JSON: ") + e.what());
  }
  auto fail = [&](const std::string& problem) { throw FormatError(json_path, -1, problem); };
  if (!model.is_object() || !model.contains("modelTopology") ||
      !model["modelTopology"].is_object() || !model["modelTopology"].contains("node") ||
      !model["modelTopology"]["node"].is_array())
    fail("not a TF.js graph model (no modelTopology.node array)");
  const json& nodes = model["modelTopology"]["node"];
  const std::string folder = fs::path(json_path).parent_path().string();
  const std::map<std::string, torch::Tensor> weights =
      ReadTfjsWeights(model.contains("weightsManifest") ? model["weightsManifest"] : json::array(),
                      folder.empty() ? "." : folder, json_path);

  TfjsGraphModel g;
  g.path_ = json_path;
  g.node_count_ = static_cast<int>(nodes.size());

  // Names, ops and inputs of every node.
  std::unordered_map<std::string, int> index;
  std::vector<std::string> names, ops;
  std::vector<std::vector<int>> inputs(nodes.size()), controls(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    const json& n = nodes[i];
    if (!n.is_object() || !n.contains("name") || !n["name"].is_string() || !n.contains("op") ||
        !n["op"].is_string())
      fail("node " + std::to_string(i) + " needs a string \"name\" and \"op\"");
    names.push_back(n["name"].get<std::string>());
    ops.push_back(n["op"].get<std::string>());
    if (!index.emplace(names.back(), static_cast<int>(i)).second)
      ThrowNodeError(json_path, names.back(), ops.back(), "a second node has this name");
    if (!KnownOps().count(ops.back()))
      ThrowNodeError(json_path, names.back(), ops.back(), "unknown op '" + ops.back() + "'");
  }
  int placeholder = -1;
  std::set<int> consumed;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const json& n = nodes[i];
    if (ops[i] == "Placeholder") {
      if (placeholder >= 0)
        ThrowNodeError(
            json_path, names[i], ops[i],
            "a second Placeholder (after '" + names[placeholder] + "'); one input is supported");
      placeholder = static_cast<int>(i);
    }
    if (!n.contains("input")) continue;
    if (!n["input"].is_array()) ThrowNodeError(json_path, names[i], ops[i], "input is not a list");
    for (const json& item : n["input"]) {
      if (!item.is_string())
        ThrowNodeError(json_path, names[i], ops[i], "an input is not a string");
      std::string ref = item.get<std::string>();
      const bool control = !ref.empty() && ref[0] == '^';
      if (control) ref = ref.substr(1);
      const size_t colon = ref.rfind(':');
      if (colon != std::string::npos) {
        const std::string port = ref.substr(colon + 1);
        ref = ref.substr(0, colon);
        if (port != "0")
          ThrowNodeError(
              json_path, names[i], ops[i],
              "input '" + item.get<std::string>() + "': only output 0 exists in the supported ops");
      }
      const auto it = index.find(ref);
      if (it == index.end())
        ThrowNodeError(json_path, names[i], ops[i],
                       "input '" + ref + "' is not a node of the graph");
      (control ? controls : inputs)[i].push_back(it->second);
      consumed.insert(it->second);
    }
  }
  if (placeholder < 0) fail("the graph has no Placeholder (input) node");

  // Outputs: the signature's, else every node that no other node uses.
  std::vector<int> outputs;
  if (model.contains("signature") && model["signature"].is_object() &&
      model["signature"].contains("outputs") && model["signature"]["outputs"].is_object()) {
    for (const auto& [key, value] : model["signature"]["outputs"].items()) {
      std::string ref = key;
      if (value.is_object() && value.contains("name") && value["name"].is_string())
        ref = value["name"].get<std::string>();
      ref = ref.substr(0, ref.rfind(':'));
      const auto it = index.find(ref);
      if (it == index.end()) fail("signature output '" + key + "' is not a node of the graph");
      outputs.push_back(it->second);
    }
  }
  if (outputs.empty())
    for (size_t i = 0; i < nodes.size(); ++i)
      if (!consumed.count(static_cast<int>(i)) && ops[i] != "Const" && ops[i] != "Placeholder")
        outputs.push_back(static_cast<int>(i));
  if (outputs.empty()) fail("the graph has no output node");

  // Topological order of the outputs' ancestors (iterative depth-first search).
  std::vector<int> state(nodes.size(), 0), order;  // 0 new, 1 on the stack, 2 done
  for (int root : outputs) {
    std::vector<std::pair<int, size_t>> stack = {{root, 0}};
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      if (next == 0) {
        if (state[node] == 2) {
          stack.pop_back();
          continue;
        }
        state[node] = 1;
      }
      const size_t total = inputs[node].size() + controls[node].size();
      if (next < total) {
        const int child = next < inputs[node].size() ? inputs[node][next]
                                                     : controls[node][next - inputs[node].size()];
        ++next;
        if (state[child] == 1)
          ThrowNodeError(json_path, names[child], ops[child], "the graph has a cycle through it");
        if (state[child] == 0) stack.push_back({child, 0});
      } else {
        state[node] = 2;
        order.push_back(node);
        stack.pop_back();
      }
    }
  }

  // The plan.
  std::vector<int> slot(nodes.size(), -1);
  for (size_t k = 0; k < order.size(); ++k) slot[order[k]] = static_cast<int>(k);
  std::vector<std::shared_ptr<Step>> steps;
  for (int node : order) {
    auto step = std::make_shared<Step>();
    step->name = names[node];
    step->op = ops[node];
    step->kind = KnownOps().at(step->op);
    const json empty = json::object();
    const json& attr = nodes[node].contains("attr") ? nodes[node]["attr"] : empty;
    const NodeAttrs a(json_path, step->name, step->op, attr);
    for (int i : inputs[node]) step->inputs.push_back(slot[i]);
    const auto [min_inputs, max_inputs] = InputCount(step->kind);
    const int count = static_cast<int>(step->inputs.size());
    if (count < min_inputs || (max_inputs >= 0 && count > max_inputs))
      a.Fail("has " + std::to_string(count) + " inputs, expects " + std::to_string(min_inputs) +
             (max_inputs == min_inputs ? ""
              : max_inputs < 0         ? " or more"
                                       : "-" + std::to_string(max_inputs)));
    switch (step->kind) {
      case OpKind::kPlaceholder: {
        g.input_name_ = step->name;
        if (a.Has("shape")) {
          const json& shape = attr["shape"];
          if (shape.contains("shape") && shape["shape"].contains("dim"))
            for (const json& d : shape["shape"]["dim"]) {
              try {
                g.input_shape_.push_back(d.contains("size") ? JsonInt(d["size"]) : -1);
              } catch (const std::exception&) {
                a.Fail("malformed shape " + shape.dump());
              }
            }
        }
        break;
      }
      case OpKind::kConst: {
        const auto it = weights.find(step->name);
        if (it == weights.end()) a.Fail("no weights entry '" + step->name + "' in the manifest");
        step->constant = it->second;
        if (a.Has("value") && attr["value"].contains("tensor")) {
          const json& tensor = attr["value"]["tensor"];
          if (tensor.contains("tensorShape")) {
            std::vector<int64_t> shape;
            const json& ts = tensor["tensorShape"];
            if (ts.contains("dim"))
              for (const json& d : ts["dim"]) {
                try {
                  shape.push_back(d.contains("size") ? JsonInt(d["size"]) : 1);
                } catch (const std::exception&) {
                  a.Fail("malformed tensorShape " + ts.dump());
                }
              }
            if (shape != step->constant.sizes().vec())
              a.Fail("shape " + ShapeString(shape) + " differs from the manifest's " +
                     ShapeString(step->constant));
          }
        }
        const std::string dtype = a.Has("dtype") ? DtypeName(attr["dtype"]) : "";
        const bool is_float = step->constant.scalar_type() == torch::kFloat;
        if ((dtype == "DT_FLOAT" && !is_float) || (dtype == "DT_INT32" && is_float))
          a.Fail("dtype " + dtype + " differs from the manifest's");
        break;
      }
      case OpKind::kConv2D:
      case OpKind::kDepthwiseConv2D:
      case OpKind::kConv2DBackpropInput: {
        a.RequireNhwc();
        std::tie(step->stride_h, step->stride_w) = a.Spatial("strides", false);
        std::tie(step->dilation_h, step->dilation_w) = a.Spatial("dilations", true);
        step->padding = a.ReadPadding(true, &step->explicit_pads);
        const int filter = inputs[node][1];
        if (ops[filter] == "Const") {
          const torch::Tensor& f =
              weights.count(names[filter]) ? weights.at(names[filter]) : torch::Tensor();
          if (f.defined()) {
            if (f.dim() != 4 || f.scalar_type() != torch::kFloat)
              a.Fail("filter '" + names[filter] + "' is " + ShapeString(f) +
                     ", not a 4-D float32 [kh, kw, in, out]");
            step->weight = TorchFilter(f, step->kind == OpKind::kDepthwiseConv2D);
          }
        }
        break;
      }
      case OpKind::kAvgPool:
        a.RequireNhwc();
        std::tie(step->kernel_h, step->kernel_w) = a.Spatial("ksize", false);
        std::tie(step->stride_h, step->stride_w) = a.Spatial("strides", false);
        step->padding = a.ReadPadding(false, &step->explicit_pads);
        break;
      case OpKind::kResizeBilinear:
        step->align_corners = a.Bool("align_corners", false);
        step->half_pixel_centers = a.Bool("half_pixel_centers", false);
        if (step->align_corners && step->half_pixel_centers)
          a.Fail("align_corners and half_pixel_centers are both true (TF refuses that)");
        break;
      default:
        break;
    }
    steps.push_back(step);
  }

  // Fold "Add(conv, per-channel const)" into the conv's bias (the selfie model has 53 of them): one
  // pass over the activation less each. Only where the conv's value has no other use.
  std::vector<int> uses(order.size(), 0);
  for (const auto& step : steps)
    for (int i : step->inputs) ++uses[i];
  for (int o : outputs) ++uses[slot[o]];
  for (const auto& add : steps) {
    if (add->kind != OpKind::kAdd) continue;
    for (int side = 0; side < 2; ++side) {
      const int conv = add->inputs[side], other = add->inputs[1 - side];
      Step& c = *steps[conv];
      const Step& b = *steps[other];
      if ((c.kind != OpKind::kConv2D && c.kind != OpKind::kDepthwiseConv2D) || uses[conv] != 1 ||
          !c.weight.defined() || c.bias.defined() || b.kind != OpKind::kConst ||
          b.constant.scalar_type() != torch::kFloat || b.constant.dim() < 1 ||
          b.constant.numel() != c.weight.size(0) ||
          b.constant.size(b.constant.dim() - 1) != c.weight.size(0))
        continue;
      c.bias = b.constant.reshape({-1}).contiguous();
      add->kind = OpKind::kForward;
      add->inputs = {conv};
      break;
    }
  }

  // Free every value after its last use (outputs are kept).
  std::vector<int> last_use(order.size(), -1);
  for (size_t k = 0; k < order.size(); ++k)
    for (int i : steps[k]->inputs) last_use[i] = static_cast<int>(k);
  for (int o : outputs) {
    g.output_slots_.push_back(slot[o]);
    g.output_names_.push_back(names[o]);
    last_use[slot[o]] = -1;
  }
  for (size_t i = 0; i < order.size(); ++i)
    if (last_use[i] >= 0) steps[last_use[i]]->free_after.push_back(static_cast<int>(i));
  g.steps_.assign(steps.begin(), steps.end());
  return g;
}

namespace {

// libtorch's intra-op thread count for a scope; the previous one is restored.
class ScopedTorchThreads {
 public:
  explicit ScopedTorchThreads(int threads) : previous_(at::get_num_threads()) {
    if (threads != previous_) at::set_num_threads(threads);
  }
  ~ScopedTorchThreads() {
    if (at::get_num_threads() != previous_) at::set_num_threads(previous_);
  }
  ScopedTorchThreads(const ScopedTorchThreads&) = delete;
  ScopedTorchThreads& operator=(const ScopedTorchThreads&) = delete;

 private:
  int previous_;
};

}  // namespace

std::vector<torch::Tensor> TfjsGraphModel::Run(const torch::Tensor& input, int threads) const {
  CheckArgument(threads >= 0,
                path_ + ": the thread count must be ≥ 0, got " + std::to_string(threads));
  CheckArgument(input.defined() && input.scalar_type() == torch::kFloat,
                path_ + ": the input must be a float32 tensor");
  if (!input_shape_.empty()) {
    bool fits = input.dim() == static_cast<int64_t>(input_shape_.size());
    for (size_t d = 0; fits && d < input_shape_.size(); ++d)
      fits = input_shape_[d] <= 0 || input.size(d) == input_shape_[d];
    CheckArgument(fits, path_ + ": input '" + input_name_ + "' must be " +
                            ShapeString(input_shape_) + " (−1 = any), is " + ShapeString(input));
  }
  const ScopedTorchThreads thread_scope(threads > 0 ? threads : ThreadCount());
  c10::InferenceMode guard;
  std::vector<Value> values(steps_.size());
  const torch::Tensor x = input.to(torch::kCPU).contiguous();
  for (size_t k = 0; k < steps_.size(); ++k) {
    const Step& s = *steps_[k];
    try {
      if (s.kind == OpKind::kPlaceholder)
        values[k] = x.dim() == 4 ? Value{x.permute({0, 3, 1, 2}), true} : Value{x, false};
      else if (s.kind == OpKind::kConst)
        values[k] = {s.constant, false};
      else
        values[k] = Execute(s, values);
    } catch (const std::invalid_argument& e) {
      ThrowNodeError(path_, s.name, s.op, e.what());
    } catch (const c10::Error& e) {
      const std::string message = e.what_without_backtrace();
      ThrowNodeError(path_, s.name, s.op, message.substr(0, message.find('\n')));
    }
    for (int i : s.free_after) values[i] = {};
  }
  std::vector<torch::Tensor> out;
  for (int o : output_slots_) out.push_back(ToTfLayout(values[o]));
  return out;
}

}  // namespace hairgan::net
