// Image comparison robust to rasterisation jitter but not to real changes.
//
// For every pixel, the difference (largest of |dR|, |dG|, |dB|, 0..255) to the *best
// matching* pixel in the other image's 3 x 3 neighbourhood, taken in both directions
// (A against B and B against A) so that both a missing and an added thin line count.
// A pixel is bad when that difference exceeds pixel_tolerance. The images differ when
// the fraction of bad pixels or the largest 8-connected blob of bad pixels exceeds its
// limit. Edges moved by up to a pixel cost nothing; a thin line removed leaves a long
// blob; a recoloured object leaves a large one. Defaults are justified in docs/rendering.md.
#pragma once

#include "render/image.h"

namespace render {

struct ImageDiffSettings {
  int pixel_tolerance = 32;         // 0..255, per channel, after the 3 x 3 best match
  double max_bad_fraction = 0.001;  // of all pixels
  int max_blob_px = 10;             // largest connected group of bad pixels
};

struct ImageDiffResult {
  bool same_size = true;
  long bad_pixels = 0;
  double bad_fraction = 0.0;
  int largest_blob_px = 0;
  int max_difference = 0;           // 0..255, after the best match
  double mean_difference = 0.0;     // 0..255, after the best match
  bool passed = false;
  Image heat_map;                   // A greyed out; differences yellow, bad pixels red
};

ImageDiffResult compare_images(const Image& a, const Image& b, const ImageDiffSettings& settings = {});

}  // namespace render
