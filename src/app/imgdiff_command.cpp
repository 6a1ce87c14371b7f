// bucketdem imgdiff A.png B.png [--out diff.png]: compares two rendered frames with the
// renderer's jitter-tolerant metric (src/render/image_diff.h); exit 0 same, 1 different.
#include <cstdio>
#include <string>

#include "app/cli.h"
#include "app/commands.h"
#include "app/output_paths.h"
#include "render/image_diff.h"
#include "render/png_io.h"

namespace app {

namespace {

constexpr const char* kDescription = R"(Compares two rendered frames. Per pixel: the largest channel difference to the best match
in the other image's 3x3 neighbourhood, both directions. A pixel is bad above --tolerance.
The images differ if bad pixels exceed --max-fraction of the image or the largest
connected blob of bad pixels exceeds --max-blob pixels.
)";

struct ImgdiffCommandLine {
  std::string a, b, out;
  render::ImageDiffSettings settings;
};

void add_options(CLI::App& app, ImgdiffCommandLine& c) {
  app.add_option("A.png", c.a, "the first image")->required()->type_name("");
  app.add_option("B.png", c.b, "the second image")->required()->type_name("");
  add_text(app, "--out", c.out, "DIFF.png", "write a heat map of the differences (bad pixels red)");
  add_integer(app, "--tolerance", c.settings.pixel_tolerance, 0, 255, "largest channel difference of a good pixel");
  add_number(app, "--max-fraction", c.settings.max_bad_fraction, number_in(0.0, 1.0), "F",
             "largest share of bad pixels in images that are the same");
  add_integer(app, "--max-blob", c.settings.max_blob_px, 0, 1'000'000'000,
              "largest connected blob of bad pixels, in pixels, in images that are the same");
}

}  // namespace

int imgdiff_command(const Args& args) {
  ImgdiffCommandLine c;
  CLI::App app(kDescription, "bucketdem imgdiff");
  set_up_command(app, "Exit codes: 0 the same, 1 different, 2 bad command line, 3 an unreadable PNG, 5 --out cannot "
                      "be written.\n");
  add_options(app, c);
  if (parse_command_line(app, args)) return kExitOk;
  const render::ImageDiffSettings& settings = c.settings;
  if (!c.out.empty()) require_writable_file_path("--out", c.out);
  const render::Image a = render::read_png(c.a), b = render::read_png(c.b);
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
  if (!c.out.empty()) {
    render::write_png(r.heat_map, c.out);
    std::printf("heat map: %s\n", c.out.c_str());
  }
  std::printf("result: %s\n", r.passed ? "SAME" : "DIFFERENT");
  return r.passed ? kExitOk : kExitFailure;
}

}  // namespace app
