// bucketdem imgdiff A.png B.png [--out diff.png]: compares two rendered frames with the
// renderer's jitter-tolerant metric (src/render/image_diff.h); exit 0 same, 1 different.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "app/commands.h"
#include "app/output_paths.h"
#include "render/image_diff.h"
#include "render/png_io.h"

namespace app {

namespace {

void print_usage() {
  const render::ImageDiffSettings d;
  std::printf(
      "usage: bucketdem imgdiff A.png B.png [--out DIFF.png] [--tolerance N] [--max-fraction F] [--max-blob N]\n\n"
      "Per pixel: the largest channel difference to the best match in the other image's 3x3\n"
      "neighbourhood, both directions. A pixel is bad above --tolerance (0..255, default %d).\n"
      "The images differ if bad pixels exceed --max-fraction (default %g) of the image or the\n"
      "largest connected blob of bad pixels exceeds --max-blob pixels (default %d).\n"
      "--out writes a heat map (bad pixels red). Exit 0: same, 1: different, 2/3: usage/input.\n",
      d.pixel_tolerance, d.max_bad_fraction, d.max_blob_px);
}

// the whole of text as a number in [lo, hi] (an integer if asked); throws invalid_argument
double number_in(const std::string& option, const std::string& text, double lo, double hi, bool integer) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
  const bool whole = error == std::errc() && end == text.data() + text.size() && !text.empty();
  if (!whole || !(x >= lo && x <= hi) || (integer && x != std::floor(x))) {
    char range[64];
    std::snprintf(range, sizeof range, "%s in [%g, %g]", integer ? "an integer" : "a number", lo, hi);
    throw std::invalid_argument(option + " expects " + range + ", got '" + text + "'");
  }
  return x;
}

}  // namespace

int imgdiff_command(const Args& args) {
  render::ImageDiffSettings settings;
  std::string inputs[2], out_path;
  int n_inputs = 0;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> const std::string& {
        if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
        return args[++i];
      };
      if (a == "--help" || a == "-h") {
        print_usage();
        return kExitOk;
      } else if (a == "--out") {
        out_path = value();
      } else if (a == "--tolerance") {
        settings.pixel_tolerance = static_cast<int>(number_in(a, value(), 0, 255, true));
      } else if (a == "--max-fraction") {
        settings.max_bad_fraction = number_in(a, value(), 0.0, 1.0, false);
      } else if (a == "--max-blob") {
        settings.max_blob_px = static_cast<int>(number_in(a, value(), 0, 1e9, true));
      } else if (!a.empty() && a[0] == '-') {
        throw std::invalid_argument("unknown option " + a);
      } else if (n_inputs < 2) {
        inputs[n_inputs++] = a;
      } else {
        throw std::invalid_argument("more than two images given");
      }
    }
    if (n_inputs != 2) throw std::invalid_argument("two PNG files are needed");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "bucketdem imgdiff: %s\n", e.what());
    print_usage();
    return kExitUsage;
  }

  if (!out_path.empty()) require_writable_file_path("--out", out_path);
  render::Image a, b;
  try {
    a = render::read_png(inputs[0]);
    b = render::read_png(inputs[1]);
  } catch (const render::ImageFileError& e) {
    std::fprintf(stderr, "bucketdem imgdiff: %s\n", e.what());
    return kExitBadInput;
  }
  const render::ImageDiffResult r = render::compare_images(a, b, settings);
  if (!r.same_size) {
    std::printf("size: %d x %d vs %d x %d\nresult: DIFFERENT (sizes differ)\n", a.width, a.height, b.width, b.height);
    return kExitFailure;
  }
  std::printf("size: %d x %d\n", a.width, a.height);
  std::printf("bad pixels: %ld (%.5f%% of the image, limit %.5f%%)\n", r.bad_pixels, 100.0 * r.bad_fraction,
              100.0 * settings.max_bad_fraction);
  std::printf("largest blob: %d px (limit %d)\n", r.largest_blob_px, settings.max_blob_px);
  std::printf("difference after 3x3 best match: max %d, mean %.4f (tolerance %d)\n", r.max_difference,
              r.mean_difference, settings.pixel_tolerance);
  if (!out_path.empty()) {
    try {
      render::write_png(r.heat_map, out_path);
      std::printf("heat map: %s\n", out_path.c_str());
    } catch (const render::ImageWriteError& e) {
      std::fprintf(stderr, "bucketdem imgdiff: %s\n", e.what());
      return kExitOutput;
    }
  }
  std::printf("result: %s\n", r.passed ? "SAME" : "DIFFERENT");
  return r.passed ? kExitOk : kExitFailure;
}

}  // namespace app
