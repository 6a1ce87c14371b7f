// The PNG reader (render::read_png: any colour type and depth, a size cap).
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const auto file = fuzz::write_input(fuzz::work_dir() / "input.png", fuzz::as_text(data, size));
  fuzz::accept_or_refuse([&] {
    const render::Image image = render::read_png(file.string());
    if (image.rgba.size() != size_t(image.width) * image.height * 4) std::abort();
  });
  return 0;
}
