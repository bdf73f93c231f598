#include "hairgan/net/conv3d_direct.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hairgan/core/errors.h"
#include "hairgan/core/threads.h"

namespace hairgan::net {
namespace {

// Direct conv vs torch conv3d on random data, for several odd sizes (W = 1 and 2 hit the row
// edge cases), with and without ReLU and residual.
TEST(Conv3dDirect, EqualsConv3d) {
  at::set_num_threads(ThreadCount());
  torch::manual_seed(3);
  struct Case {
    int cin, cout, d, h, w;
  };
  for (const Case c : {Case{3, 3, 12, 16, 16}, Case{2, 5, 3, 7, 9}, Case{1, 1, 1, 1, 1},
                       Case{3, 2, 4, 3, 2}, Case{4, 3, 5, 2, 33}}) {
    const torch::Tensor in = torch::randn({c.cin, c.d, c.h, c.w});
    const torch::Tensor w = torch::randn({c.cout, c.cin, 3, 3, 3});
    const torch::Tensor b = torch::randn({c.cout});
    const torch::Tensor res = torch::randn({c.cout, c.d, c.h, c.w});
    const torch::Tensor ref = torch::conv3d(in.unsqueeze(0), w, b, 1, 1).squeeze(0);
    for (bool relu : {false, true}) {
      for (bool with_res : {false, true}) {
        torch::Tensor expected = relu ? torch::relu(ref) : ref;
        if (with_res) expected = expected + res;
        torch::Tensor out = torch::empty_like(expected);
        Conv3x3x3Direct({c.cin, c.cout, c.d, c.h, c.w}, in.data_ptr<float>(), w.data_ptr<float>(),
                        b.data_ptr<float>(), relu, with_res ? res.data_ptr<float>() : nullptr,
                        out.data_ptr<float>());
        EXPECT_LT((out - expected).abs().max().item<float>(),
                  1e-5 * (1 + ref.abs().max().item<float>()))
            << c.cin << "→" << c.cout << " " << c.d << "×" << c.h << "×" << c.w << " relu=" << relu
            << " res=" << with_res;
      }
    }
  }
}

TEST(Conv3dDirect, OneHotKernelShifts) {
  // A kernel with one 1 at (a, b, c) shifts the volume by (a−1, b−1, c−1), zero-filled: a known
  // answer that does not depend on torch.
  const int D = 3, H = 4, W = 5;
  std::vector<float> in(D * H * W);
  for (size_t i = 0; i < in.size(); ++i) in[i] = static_cast<float>(i + 1);
  std::vector<float> weight(27, 0.0f), out(in.size());
  const float bias = 0.5f;
  weight[2 * 9 + 0 * 3 + 2] = 1.0f;  // a = 2, b = 0, c = 2: out(d,h,w) = in(d+1, h−1, w+1)
  Conv3x3x3Direct({1, 1, D, H, W}, in.data(), weight.data(), &bias, false, nullptr, out.data());
  for (int d = 0; d < D; ++d)
    for (int h = 0; h < H; ++h)
      for (int w = 0; w < W; ++w) {
        const bool inside = d + 1 < D && h - 1 >= 0 && w + 1 < W;
        const float expected = bias + (inside ? in[((d + 1) * H + h - 1) * W + w + 1] : 0.0f);
        EXPECT_EQ(out[(d * H + h) * W + w], expected) << d << "," << h << "," << w;
      }
  EXPECT_THROW(
      Conv3x3x3Direct({1, 1, 0, H, W}, in.data(), weight.data(), &bias, false, nullptr, out.data()),
      InvalidArgument);
}

}  // namespace
}  // namespace hairgan::net
