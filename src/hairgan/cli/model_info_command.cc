// `hairgan model-info`: the layer tables of G and D at a preset (DESIGN.md §4, §5).
#include <cstdio>
#include <sstream>
#include <string>

#include "hairgan/cli/commands.h"
#include "hairgan/core/threads.h"
#include "hairgan/net/networks.h"

namespace hairgan::cli {
namespace {

std::string ShapeString(const std::vector<int64_t>& shape) {
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < shape.size(); ++i) out << (i ? ", " : "") << shape[i];
  out << "]";
  return out.str();
}

void PrintTable(const char* title, const std::vector<net::LayerInfo>& rows, int64_t module_count) {
  std::printf("%s\n", title);
  std::printf("  %-24s %-4s %-26s %12s %10s\n", "layer", "kind", "output (B = 1)", "parameters",
              "GFLOP");
  int64_t params = 0;
  double flop = 0;
  for (const auto& row : rows) {
    std::printf("  %-24s %-4s %-26s %12lld %10.3f\n", row.name.c_str(), row.kind.c_str(),
                ShapeString(row.shape).c_str(), static_cast<long long>(row.parameters),
                2.0 * row.macs / 1e9);
    params += row.parameters;
    flop += 2.0 * row.macs;
  }
  std::printf("  total: %lld parameters (%.2f M; module: %lld), forward %.2f GFLOP per sample\n\n",
              static_cast<long long>(params), params / 1e6, static_cast<long long>(module_count),
              flop / 1e9);
}

}  // namespace

void AddModelInfoCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "model-info",
      "Print the layer tables (name, output shape, parameters, GFLOP = 2 x multiply-adds) of the "
      "generator and the discriminator at a preset");
  auto preset = std::make_shared<std::string>("paper");
  cmd->add_option("--preset", *preset, "Network size: paper, cpu or tiny (DESIGN.md §4)")
      ->default_val("paper");
  cmd->callback([preset]() {
    at::set_num_threads(ThreadCount());  // libtorch defaults to 1 thread here
    const Preset& p = GetPreset(*preset);
    std::printf("preset %s: maps [B, 4, %d, %d] -> volume [B, 3, %d, %d, %d], channels / %d\n\n",
                p.name.c_str(), p.image_size, p.image_size, p.depth, p.height, p.width,
                p.channel_divisor);
    PrintTable("Generator", net::DescribeGenerator(p), net::CountParameters(*net::Generator(p)));
    PrintTable("Discriminator", net::DescribeDiscriminator(p),
               net::CountParameters(*net::Discriminator(p)));
  });
}

}  // namespace hairgan::cli
