// Generator forward timing on CPU: plain libtorch module vs FastGeneratorForward, same threads,
// same weights, same input, in one run. Prints medians over --repeats runs, GFLOP (2 × MACs,
// analytic) and GFLOP/s, for the 2D part (trunk + heads + ϖ) and the 3D part (refinement); and
// FastGeneratorForward with the 2D part in bfloat16 (FastForwardOptions::bfloat16).
//
//   hairgan_net_bench [--preset paper] [--repeats 3] [--threads 0] [--peak 240]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "hairgan/core/threads.h"
#include "hairgan/net/inference.h"
#include "hairgan/net/networks.h"

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hairgan;
  std::string preset_name = "paper";
  int repeats = 3, threads = 0;
  double peak = 240;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--preset"))
      preset_name = argv[i + 1];
    else if (!std::strcmp(argv[i], "--repeats"))
      repeats = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads"))
      threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--peak"))
      peak = std::atof(argv[i + 1]);
  }
  SetThreadCount(threads);
  at::set_num_threads(ThreadCount());
  const Preset& preset = GetPreset(preset_name);
  double flop_2d = 0, flop_3d = 0;
  for (const auto& row : net::DescribeGenerator(preset))
    (row.kind == "C3" ? flop_3d : flop_2d) += 2.0 * row.macs;
  std::printf("preset %s, threads %d (torch %d), mkldnn %d, GFLOP 2D %.2f 3D %.3f\n",
              preset.name.c_str(), ThreadCount(), at::get_num_threads(), int(torch::hasMKLDNN()),
              flop_2d / 1e9, flop_3d / 1e9);

  torch::manual_seed(1);
  net::Generator g(preset);
  g->eval();
  const torch::Tensor x = torch::rand({1, 4, preset.image_size, preset.image_size});
  std::vector<double> plain_2d, plain_3d, fast_2d, fast_3d, bf16_2d, bf16_3d;
  torch::Tensor plain_out, fast_out, bf16_out;
  net::FastForwardOptions bf16_options;
  bf16_options.bfloat16 = true;
  for (int r = 0; r <= repeats; ++r) {  // r = 0 is a warm-up
    {
      torch::NoGradGuard no_grad;
      double t0 = Now();
      torch::Tensor v = g->Heads(g->Trunk(x));
      double t1 = Now();
      plain_out = g->Refine(v);
      double t2 = Now();
      if (r) plain_2d.push_back(t1 - t0), plain_3d.push_back(t2 - t1);
    }
    {
      double t0 = Now();
      torch::Tensor v = net::FastGeneratorHeads(g, x);
      double t1 = Now();
      fast_out = net::FastGeneratorRefine(g, v);
      double t2 = Now();
      if (r) fast_2d.push_back(t1 - t0), fast_3d.push_back(t2 - t1);
    }
    {
      double t0 = Now();
      torch::Tensor v = net::FastGeneratorHeads(g, x, bf16_options);
      double t1 = Now();
      bf16_out = net::FastGeneratorRefine(g, v, bf16_options);
      double t2 = Now();
      if (r) bf16_2d.push_back(t1 - t0), bf16_3d.push_back(t2 - t1);
    }
    std::printf("run %d: plain %.3f + %.3f s, fast %.3f + %.3f s\n", r,
                plain_2d.empty() ? 0 : plain_2d.back(), plain_3d.empty() ? 0 : plain_3d.back(),
                fast_2d.empty() ? 0 : fast_2d.back(), fast_3d.empty() ? 0 : fast_3d.back());
  }
  const double diff = (fast_out - plain_out).abs().max().item<double>();
  const double scale = plain_out.abs().max().item<double>();
  auto report = [&](const char* name, const std::vector<double>& t2,
                    const std::vector<double>& t3) {
    const double a = Median(t2), b = Median(t3);
    std::vector<double> tot(t2.size());
    for (size_t i = 0; i < t2.size(); ++i) tot[i] = t2[i] + t3[i];
    const double t = Median(tot);
    std::printf(
        "%-6s total %.3f s (%.1f GFLOP/s, %.2f of %.0f peak) | 2D %.3f s (%.1f GFLOP/s) | "
        "3D %.4f s (%.2f GFLOP/s)\n",
        name, t, (flop_2d + flop_3d) / t / 1e9, (flop_2d + flop_3d) / t / 1e9 / peak, peak, a,
        flop_2d / a / 1e9, b, flop_3d / b / 1e9);
  };
  report("plain", plain_2d, plain_3d);
  report("fast", fast_2d, fast_3d);
  report("bf16", bf16_2d, bf16_3d);
  std::printf("max |fast − plain| = %.3g (max |plain| = %.3g)\n", diff, scale);
  // bfloat16 against float32 (random weights, so only a rough guide; docs/net.md has the cost on
  // the trained model): mean relative difference and the share of voxels whose occupancy
  // (|v| > 0.5) differs.
  const double bf16_relative =
      (bf16_out - fast_out).abs().mean().item<double>() / fast_out.abs().mean().item<double>();
  const torch::Tensor occ_a = fast_out.norm(2, 1) > 0.5, occ_b = bf16_out.norm(2, 1) > 0.5;
  const double occupancy_flips = (occ_a != occ_b).to(torch::kFloat).mean().item<double>();
  std::printf(
      "bf16 vs float32: mean relative difference %.4f, occupancy differs on %.4f %% of voxels\n",
      bf16_relative, 100 * occupancy_flips);
  return 0;
}
