// The Hair-GANs / NeuralHDHair lab layout of the network input X.
//
// A lab sample folder holds three 8-bit PNGs of S × S pixels (S = 1024 in the lab data):
//   Ori.png    RGB: R = (dx + 1)/2, G = (dy + 1)/2 of the unit 2D growth direction, B = 0;
//              (0, 0, 0) outside the hair.
//   Conf.png   grey: orientation confidence in [0, 1] (0 outside the hair).
//   Depth.png  grey: bust depth in [0, 1] (0 outside the bust).
// These are exactly X's channels 0..3 (DESIGN.md §3) times 255, so X = [Ori.R, Ori.G, Conf,
// Depth]/255.
//
// What the lab code shows (read with the `search` tool, nothing copied):
// - Hair-GANs (MengZephyr/HairGANs, utils.py) loads the input as [Ori R, Ori G, Conf, Depth] / 255
// in
//   that channel order (OpenCV BGR split, R = index 2, G = index 1; Conf and Depth read as grey).
// - The authors' orientation code (Ori_Conf_from_Img/HairBuilder.cpp) builds its Gabor kernel with
//   the wave along x' = tx·cosθ − ty·sinθ (tx = column, ty = row offset, rows going DOWN), so the
//   stripes run along (sinθ, cosθ) in (column, row) axes; it stores the vector (sinθ, −cosθ), i.e.
//   the same line with the row axis negated, as R = x, G = y: **y points up** in Ori.png, and B =
//   0. That agrees with DESIGN.md §3 (x right, y up).
// - NeuralHDHair (KeyuWu-CS/NeuralHDHair, Code/Tools/utils.py) reads Ori.png's R and G the same way
//   and, for a horizontal mirror, negates R only: R is x.
// - Depth.png: the paper divides the bust-to-camera distance by the box depth D; Hair-GANs reads it
// as
//   grey / 255, NeuralHDHair's older loader reads its R channel / 255. We write a grey PNG (R = G =
//   B), so both readers get ch3 = (z_surface − z_min)/D_box (nearer is brighter, DESIGN.md §3).
//   Whether the lab's own files are nearer-brighter could not be checked (its PNGs are binary); a
//   file with the opposite sense would need 1 − ch3 inside the bust.
// On reading, a pixel is hair where Ori.png's R or G is non-zero (a unit vector never encodes to
// (0, 0): the smallest value per channel is (1 − 1/√2)/2 ≈ 0.146); colour PNGs for Conf/Depth are
// read through their luminance.
#pragma once

#include <string>

#include "hairgan/core/types.h"

namespace hairgan {

// Reads `folder`/Ori.png, Conf.png and Depth.png (all present, same square size) into X, Maps
// [4, S, S]. `size` ≤ 0 keeps the files' size; otherwise the maps are resized to size × size with
// area averaging: hair coverage, direction vectors (weighted by coverage), confidence (averaged
// over the hair part) and depth are averaged separately; a result pixel is hair when at least half
// of it is covered, its direction is the renormalised average vector. Throws IoError / FormatError
// naming the file, InvalidArgument for sizes that disagree.
Maps ReadLabMaps(const std::string& folder, int size = 0);

// Writes X (Maps with 3 or 4 channels in [0, 1]) as `folder`/Ori.png, Conf.png and Depth.png (the
// latter only with 4 channels), 8-bit, each written atomically. The folder is created if needed.
void WriteLabMaps(const std::string& folder, const Maps& maps);

// The network input X of one image at the model's size, from any of the places hairgan and the lab
// keep it: an x.npy file (io/maps_io.h ReadMapsNpy: uint8 or float32 [4, S, S]), a folder holding
// x.npy (written by `hairgan orient`, `photo` or `reconstruct`), or a lab folder (Ori.png,
// Conf.png, Depth.png; ReadLabMaps resizes it to `size`). A folder with Ori.png is read as a lab
// folder. Throws InvalidArgument for a folder with neither or an x.npy of another size than `size`,
// and the readers' IoError / FormatError.
Maps ReadNetworkInput(const std::string& input, int size);

}  // namespace hairgan
