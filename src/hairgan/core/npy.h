// NumPy .npy files (format version 1.0/2.0), C order, little endian (DESIGN.md §3).
//
// Written files load with plain `numpy.load(path)`; no project code is needed on the Python side.
// Supported dtypes: float32 ('<f4'), int8 ('|i1'), uint8 ('|u1'). Orientation volumes as .npy:
// io/volume_npy.h; the network input X: io/maps_io.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

enum class NpyType { kFloat32, kInt8, kUint8 };

// A loaded array: dtype, shape (C order) and the raw little-endian element bytes.
struct NpyArray {
  NpyType type = NpyType::kFloat32;
  std::vector<int64_t> shape;
  std::vector<uint8_t> bytes;

  int64_t ElementCount() const;
  // Elements as float: float32 as is, int8 and uint8 multiplied by `integer_scale`.
  std::vector<float> ToFloat(float integer_scale = 1.0f) const;
};

// Writes an array; `data` holds product(shape) elements in C order. Atomic (see file_util.h).
void WriteNpy(const std::string& path, const std::vector<int64_t>& shape, const float* data);
void WriteNpy(const std::string& path, const std::vector<int64_t>& shape, const int8_t* data);
void WriteNpy(const std::string& path, const std::vector<int64_t>& shape, const uint8_t* data);

// Reads an array; throws IoError or FormatError (naming the file and byte offset) for a missing
// file, a bad magic string, an unsupported dtype, Fortran order or a size that disagrees with the
// shape.
NpyArray ReadNpy(const std::string& path);
// Same on bytes already in memory; `name` is used in error messages.
NpyArray ParseNpy(const std::vector<uint8_t>& bytes, const std::string& name);

}  // namespace hairgan
