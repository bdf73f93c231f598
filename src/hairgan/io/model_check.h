// Checks a writer applies to a HairModel before writing anything (internal to the io layer).
#pragma once

#include <cmath>
#include <string>

#include "hairgan/core/errors.h"
#include "hairgan/core/types.h"

namespace hairgan::io_internal {

// Throws InvalidArgument naming `path`, the strand and the point when a coordinate is NaN or ±Inf,
// or when a strand has fewer than `min_points` points.
inline void CheckModelForWriting(const HairModel& model, const std::string& path,
                                 size_t min_points) {
  for (size_t s = 0; s < model.strands.size(); ++s) {
    const Strand& strand = model.strands[s];
    if (strand.size() < min_points) {
      throw InvalidArgument(path + ": strand " + std::to_string(s) + " has " +
                            std::to_string(strand.size()) + " points; this format needs at least " +
                            std::to_string(min_points) +
                            " (use 1 point for \"no hair at this root\")");
    }
    for (size_t i = 0; i < strand.size(); ++i) {
      if (!strand[i].allFinite()) {
        throw InvalidArgument(path + ": strand " + std::to_string(s) + " point " +
                              std::to_string(i) +
                              " has a non-finite coordinate; nothing was written");
      }
    }
  }
}

}  // namespace hairgan::io_internal
