// Automatic hair segmentation of an aligned portrait (DESIGN.md §1).
//
// With a person matte (`person`: the learned matte of person_matte.h warped into the aligned
// image; docs/photo.md "Hair mask v2"): hair ⊂ person (matte ≥ person_threshold). At work_size,
// "up" perpendicular to the eye line, a skin colour model (a Gaussian in CIE L*a*b*, its farthest
// quarter dropped, colour_variance_floor added) is fitted on the cheeks under the eyes and the nose
// (landmark polygons), and on the forehead strip forehead_strip_m above the inner brows when that
// strip's mean is within forehead_delta_e of the cheeks'; skin = within skin_distance
// (Mahalanobis). The crown = non-skin person pixels above the brows by more than crown_fraction of
// the brow → person-top distance and within crown_half_width face widths of the face's centre
// line, eroded by crown_erode_m; its colours = 3 Gaussian clusters (k-means). GrabCut seeds:
// definite background = outside the person or farther than max_hair_reach_m from the head
// silhouette above the chin (1.5 × below it), the face hull (below), skin within skin_reach_m of
// the face (forehead, temples, ears) unless nearer the crown's colours than the skin's (a fringe of
// blond hair), the neck column below the chin, pixels outside the photo; definite hair = the
// crown; probable hair = the rest of the person above the chin and beside the neck down to
// long_hair_below_chin face widths under it (long hair); probable background = the rest of the
// person below the chin, skin-coloured pixels, and pixels nearer (Mahalanobis) the skin's colour
// model than the crown's clusters (a receding forehead lighter or redder than the cheeks). A
// person matte shared by several faces (a group photo, a collage) is cut to this face's part
// before it comes here (photo_to_maps.h, NearestFaceRegion). Outside the person the image handed
// to GrabCut is one flat colour, so its background model learns face, skin and clothes, not the
// real background (dark hair on a dark background stays hair). Then the Gabor cue, the components
// touching the definite hair, small holes, ∩ person. Headwear (the hair above the crown level far
// in colour from the hair beside the face, headwear_delta_e): the cap (that hair above the brows,
// of the crown's colours) becomes definite background and the pixels next to the face outline that
// are of neither the cap's nor the skin's colours definite hair, and GrabCut runs again. Then the
// up-sampling as below. Doubts go to `warnings` (hair on the image / photo edge, headwear, an
// unusual hair area, no non-skin crown); see HairMaskOptions. Still wrong on the hair under a cap
// (grey locks of the skin's lightness), foreheads lighter than the cheeks, dark hair against dark
// clothes, the hairline's rim, and collages (docs/photo.md).
//
// Without a person matte (empty `person`): OpenCV GrabCut (iterated graph cuts on colour Gaussian
// mixtures, Rother et al. 2004), run on the aligned model-space image shrunk to `work_size`²,
// seeded from geometry that the alignment provides — the detected landmarks mapped into model space
// and the silhouette of the posed bust (its depth map > 0), which lies where the head lies in the
// photo:
//   definite background  the face: convex hull of the jaw (0–16), the eyes and the brows moved
//                        `brow_drop` of the way down towards the eyes, shrunk by `face_shrink`;
//                        the front of the neck (below the chin, narrower than the jaw);
//                        everything farther than `max_hair_reach_m` from the head silhouette and
//                        above the chin; pixels outside the photo;
//   definite hair        the cap of the head silhouette above the brows by more than
//                        `crown_fraction` of the brow → head-top distance ("up" is perpendicular
//                        to the eye line), eroded by `crown_erode_m`;
//   probable hair        the head silhouette above the eyes, grown by `hair_band_m`, and its
//                        continuation down the sides to the chin (the face excluded);
//   probable background  everything else (body, background, below the shoulders).
// After `grabcut_iterations` iterations, the Gabor texture cue removes untextured "hair" next to
// the face above the eyes (bare forehead, temples; see texture_ratio); then the hair is the union
// of the (probable) foreground components that touch the definite hair, holes smaller than
// `max_hole_fraction` of the hair area are filled, the face stays excluded, and the mask is brought
// back to full size through a smoothed up-sampling (bilinear of the blurred low-resolution mask,
// threshold ½). Fails (the mask is then wrong, not an error) on bald heads (the crown seed is not
// hair), hair of the background's colour, and headwear; `mask_path` (PhotoOptions,
// photo/user_mask.h) overrides it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "hairgan/core/types.h"

namespace hairgan {

// Lengths (the fields ending in _m) are metres on a face whose eyes lie reference_iod_m apart in
// model space; on a photo they scale with its aligned eyes' distance (eye centres), which measures
// the size of its head in model space, so they follow the person and the bust the photo was
// aligned onto. The lengths were tuned on an earlier bust with a narrower face; 0.11 m is the
// reference that fits them to today's bust (its eyes 88 mm apart, as the USC head's), chosen on
// the development set (docs/photo.md).
struct HairMaskOptions {
  double reference_iod_m = 0.11;  // m, > 0
  int work_size = 256;            // GrabCut resolution, pixels (64 .. 1024)
  int grabcut_iterations = 4;     // 1 .. 20
  double face_shrink = 0.06;      // face hull shrunk by this fraction of its size, [0, 0.5]
  double brow_drop = 0.2;         // brows moved this fraction towards the eyes, [0, 1]
  double crown_fraction = 0.55;  // definite hair above brows + this × (head top − brows), (0, 1)
  double crown_erode_m = 0.01;   // m, ≥ 0
  double hair_band_m = 0.04;     // m, probable hair beyond the head silhouette, ≥ 0
  double max_hair_reach_m = 0.14;  // m, definite background beyond this from the head, > band
  double max_hole_fraction = 0.02;
  // Gabor texture cue: within face_margin_m of the face, above the eye line and below the crown,
  // hair pixels whose orientation confidence (1 iteration, averaged over texture_radius_m) is under
  // texture_ratio × its median over the crown seed are dropped; 0 = off. [0, 1).
  double texture_ratio = 0.4;
  double texture_radius_m = 0.01;  // m, > 0
  double face_margin_m = 0.03;     // m, ≥ 0
  // With a person matte (EstimateHairMask's `person`):
  double person_threshold = 0.5;  // person = matte ≥ this, (0, 1)
  // Skin: within this Mahalanobis distance of the cheeks' and nose's L*a*b* Gaussian, ≥ 0.
  double skin_distance = 3.0;
  double colour_variance_floor = 4.0;  // added to the colour models' variances, ≥ 0
  // The forehead strip (this far above the inner brows, m > 0) joins the skin samples when its
  // mean colour is within forehead_delta_e (ΔE) of the cheeks'.
  double forehead_strip_m = 0.02, forehead_delta_e = 15.0;
  double skin_reach_m = 0.08;  // m, skin this close to the face is not hair, ≥ 0
  double neck_fraction = 0.6;  // below the chin, |across| < this × half the jaw is neck, [0, 1]
  // The crown seed lies within this × the face width (landmarks 0–16) of the face's centre
  // line, (0, 2] (not a neighbour's hair in a group photo or a collage).
  double crown_half_width = 0.6;
  // Long hair: the person down to long_hair_below_chin × the face width below the chin, farther
  // than long_hair_across × the face width from its centre line, is probable hair (beside the
  // neck), ≥ 0.
  double long_hair_below_chin = 0.5, long_hair_across = 0.5;
  // The hair found below the chin is dropped when its mean colour is farther than this (ΔE, CIE76)
  // from the hair's above the chin (clothes, not long hair), ≥ 0.
  double long_hair_delta_e = 25.0;
  // Headwear (the headwear warning): the cap is the hair above the brows within cap_distance
  // (Mahalanobis) of the crown's colour clusters; the hair beside the face is sought within
  // lock_band × the face width outside its outline, from the chin to lock_above_brows × the face
  // width above the brows, farther than lock_across × the face width from its centre line,
  // farther than cap_distance from the cap's colours and lock_skin_distance from the skin's.
  double cap_distance = 2.0, lock_band = 0.25, lock_above_brows = 0.1, lock_across = 0.35;
  double lock_skin_distance = 2.0;
  // Doubt warnings: more hair pixels than this × work_size on the image / photo edge; the crown's
  // mean colour farther than this (ΔE, CIE76) from the hair beside the face; a hair area outside
  // [min, max] × the face hull's.
  double border_warning_fraction = 0.1;
  double headwear_delta_e = 45.0;
  // Hair cut off by the photo's edge (a portrait cropped through the head; with `coverage` only):
  // when at least outside_min_fraction of the photo-edge pixels next to the head (the posed bust's
  // silhouette above the chin grown by outside_band_m) are hair, the hair goes on outside the
  // photo over that grown head (the components of it that the hair reaches), so the crown above
  // the photo's top edge is not bald. 0 = off; m ≥ 0, fraction in (0, 1].
  double outside_band_m = 0.02, outside_min_fraction = 0.3;
  double min_hair_to_face = 0.25, max_hair_to_face = 4.0;

  void Check() const;  // throws InvalidArgument naming the field
};

// GrabCut seed labels, for inspection: [v·S + u] with 0 = definite background, 1 = definite hair,
// 2 = probable background, 3 = probable hair (OpenCV's GC_* values), at the mask's full size.
struct HairMaskSeeds {
  int size = 0;
  std::vector<uint8_t> labels;
};

// The hair mask of the aligned S × S image (RGB in [0, 1]): S·S bytes [v·S + u], 1 = hair.
// `aligned_landmarks`: the 68 landmarks in model-image pixels at S (Alignment::PhotoToModel);
// `bust_depth`: BustDepthMap of the posed bust at S (> 0 inside its silhouette); `coverage`:
// empty or S·S bytes, 0 where the aligned image lies outside the photo. Throws InvalidArgument for
// inconsistent sizes. `seeds`, when given, receives the seed labels. `person`: empty (the method
// without a matte) or S·S person probabilities (PhotoResult::person); `warnings`, when given,
// receives the doubts (with a matte only).
std::vector<uint8_t> EstimateHairMask(const HairMaskOptions& options, const Image& aligned,
                                      const std::vector<Eigen::Vector2d>& aligned_landmarks,
                                      const std::vector<float>& bust_depth,
                                      const std::vector<uint8_t>& coverage = {},
                                      HairMaskSeeds* seeds = nullptr,
                                      const std::vector<float>& person = {},
                                      std::vector<std::string>* warnings = nullptr);

}  // namespace hairgan
