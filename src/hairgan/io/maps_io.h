// The network input X on disk (DESIGN.md §3 "Maps X"): the one reader and the one writer of
// `x.npy`, and the reader of the orientation pictures Ori.png + Conf.png.
//
// dtype rule: `x.npy` is **uint8** [C, S, S] (C = 4 for X), each value round(255 · clamp(v, 0, 1)),
// C order (byte (c·S + v)·S + u; row v = 0 at the top, the channel order of DESIGN.md §3). Every
// writer uses it (`hairgan photo`, `reconstruct`, `orient`, the dataset samples): 8 bits per value
// is what the training samples and the lab's PNGs hold, so the X of a photo on disk is quantised
// exactly as the X the network was trained on, at a quarter of float32's size. The reader accepts
// uint8 (÷ 255) and float32 (values as stored, e.g. X written by other tools); int8 is refused.
//
// The lab layout with Depth.png and resizing (OpenCV) is orient/lab_maps.h ReadLabMaps; it reads
// the same Ori.png / Conf.png encoding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

// round(255 · clamp(v, 0, 1)) per value, in `maps.data` order: the bytes of x.npy.
std::vector<uint8_t> QuantizeMaps(const Maps& maps);

// Writes `maps` as a uint8 .npy of shape [C, H, W] (the dtype rule above), atomically.
void WriteMapsNpy(const std::string& path, const Maps& maps);

// Reads a uint8 (÷ 255) or float32 .npy of shape [C, H, W] into Maps. `channels` > 0 requires
// [channels, S, S] (square); 0 takes any C ≥ 1 and any H × W. Throws IoError (missing file, a
// folder) or FormatError naming the file (not .npy, int8, wrong shape).
Maps ReadMapsNpy(const std::string& path, int channels = 4);

// `folder`/Ori.png (R = ch0, G = ch1) and Conf.png (grey = ch2, the first channel of a colour
// picture) → Maps [3, S, S] at the files' size, values as stored (8-bit ÷ 255): the orientation
// channels of X as `hairgan orient` and the lab write them. Throws InvalidArgument when `folder`
// is not a folder or lacks either file, FormatError naming the file for a grey Ori.png, sizes
// that differ, or pictures that are not square.
Maps ReadOrientationPngs(const std::string& folder);

}  // namespace hairgan
