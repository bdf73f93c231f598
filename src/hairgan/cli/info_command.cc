// hairgan info FILE: a summary of a strand file, in the manner of OpenVDB's vdb_print.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "hairgan/cli/commands.h"
#include "hairgan/cli/strand_options.h"
#include "hairgan/core/file_util.h"
#include "hairgan/io/cyhair.h"
#include "hairgan/io/hair_stats.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/io/usc_data.h"

namespace hairgan::cli {

namespace {

std::string FlagNames(uint32_t flags) {
  static const char* names[] = {"segments", "points", "thickness", "transparency", "colours"};
  std::string s;
  for (int b = 0; b < 5; ++b) {
    if (flags & (1u << b)) s += std::string(s.empty() ? "" : ", ") + names[b];
  }
  if (flags >> 5) s += std::string(s.empty() ? "" : ", ") + "unknown bits";
  return s;
}

std::string InfoText(const HairFileContents& c) {
  std::string s;
  for (char ch : c.info) {
    if (ch == '\0') break;
    s += (ch >= 32 && ch < 127) ? ch : '?';
  }
  return s;
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  struct Args {
    std::string path, lower_case_frame = "neuralhdhair";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Print a summary of a strand file (.data or .hair): format and header, strand and point "
      "counts, points per strand and strand length (min / median / max), and the model-space "
      "bounding box");
  cmd->add_option("file", args->path, "Strand file (.data or .hair)")->required();
  AddLowercaseHairFrameOption(cmd, &args->lower_case_frame);
  cmd->callback([args]() {
    const std::string& path = args->path;
    const std::string ext = FileExtension(path);
    HairModel model;
    std::vector<std::string> header;
    if (ext == ".hair") {
      const HairFileContents c = ReadHairFileContents(path);
      HairFileReadOptions options;
      options.lower_case_frame = LowerCaseHairFrameFromName(args->lower_case_frame);
      model = HairModelFromHairFile(c, options);
      char line[256];
      if (c.variant == HairFileVariant::kLabHeaderless) {
        header.push_back(
            "format: .hair, header-less lab layout (uint32 counts, uint16 points per strand)");
      } else {
        std::snprintf(line, sizeof(line), "format: .hair, cyHair signature \"%s\"%s",
                      c.variant == HairFileVariant::kCyHair ? "HAIR" : "hair",
                      c.variant == HairFileVariant::kCyHair ? ""
                      : options.lower_case_frame == LowerCaseHairFrame::kNeuralHdHair
                          ? " (lab variant: points converted from the NeuralHDHair grid frame)"
                          : " (lab variant: points taken as model space)");
        header.push_back(line);
        std::snprintf(line, sizeof(line), "arrays: %s (flags 0x%x)", FlagNames(c.flags).c_str(),
                      c.flags);
        header.push_back(line);
        std::snprintf(line, sizeof(line),
                      "defaults: segments %u, thickness %g, transparency %g, colour (%g, %g, %g)",
                      c.default_segment_count, c.default_thickness, c.default_transparency,
                      c.default_color[0], c.default_color[1], c.default_color[2]);
        header.push_back(line);
        header.push_back("info: \"" + InfoText(c) + "\"");
      }
    } else if (ext == ".data") {
      model = ReadUscDataFile(path);
      header.push_back("format: .data, USC-HairSalon (int32 counts, float32 points)");
    } else {
      model = ReadHairModel(path);  // throws InvalidArgument naming the readable formats
    }
    const HairModelStats st = ComputeHairModelStats(model);
    std::printf("%s (%llu bytes)\n", path.c_str(),
                static_cast<unsigned long long>(std::filesystem::file_size(path)));
    for (const std::string& h : header) std::printf("    %s\n", h.c_str());
    std::printf("    strands: %lld (%lld with at least 2 points, %lld one-point \"no hair\" roots",
                static_cast<long long>(st.strands), static_cast<long long>(st.non_empty_strands),
                static_cast<long long>(st.strands - st.non_empty_strands));
    std::printf(")\n    points: %lld\n", static_cast<long long>(st.points));
    std::printf("    points per strand: min %lld, median %g, max %lld\n",
                static_cast<long long>(st.min_points), st.median_points,
                static_cast<long long>(st.max_points));
    std::printf(
        "    length (cm, strands with at least 2 points): min %.2f, median %.2f, max %.2f\n",
        st.min_length_cm, st.median_length_cm, st.max_length_cm);
    if (st.points > 0) {
      std::printf(
          "    bounding box (model space, m): x [%.4f, %.4f], y [%.4f, %.4f], z [%.4f, %.4f]\n",
          st.box_min.x(), st.box_max.x(), st.box_min.y(), st.box_max.y(), st.box_min.z(),
          st.box_max.z());
    } else {
      std::printf("    bounding box: empty (no points)\n");
    }
  });
}

}  // namespace hairgan::cli
