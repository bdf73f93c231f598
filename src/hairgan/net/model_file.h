// Generator model files (.pt).
//
// A model file is one torch::pickle_save'd dictionary, which Python reads with no project code:
//     m = torch.load("model.pt")
//     m["format"]      "hairgan-generator"
//     m["version"]     1
//     m["preset"]      "paper" | "cpu" | "tiny"      (DESIGN §4; fixes every size of the network)
//     m["state_dict"]  {parameter name: float32 tensor}, names as GeneratorImpl registers them
//                      ("down1.shortcut.conv2.weight", "head_x.res1.first.conv2.bias", ...)
//     m["meta"]        a JSON object as a string (json.loads(m["meta"])): training step, losses,
//                      data set, ... whatever the writer put there; "{}" when nothing
// LoadGenerator rebuilds the module from the stored preset, so users never pass the preset.
#pragma once

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>

#include "hairgan/core/model_space.h"
#include "hairgan/net/networks.h"

namespace hairgan::net {

struct LoadedGenerator {
  Generator generator{nullptr};  // float32, on the CPU, in eval mode
  Preset preset;                 // the preset it was built for
  nlohmann::json meta;           // the writer's metadata (an object)
};

// Writes `generator` (any device; stored as float32 CPU tensors) with its preset and `meta` (must
// be a JSON object) to `path` atomically. Throws InvalidArgument for a non-object meta, IoError
// when the file cannot be written.
void SaveGenerator(const std::string& path, const Generator& generator,
                   const nlohmann::json& meta = nlohmann::json::object());

// Reads a file written by SaveGenerator. Throws IoError when it cannot be read, FormatError (naming
// the path and the problem: not a hairgan generator, unknown preset, missing or extra parameter,
// wrong shape) when its content does not match.
LoadedGenerator LoadGenerator(const std::string& path);

}  // namespace hairgan::net
