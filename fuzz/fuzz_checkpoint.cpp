// The checkpoint loader (scene::load_checkpoint). The first byte's low bit chooses the
// file: the rest of the input as it is, or with its CRC-32 appended, so that mutations
// reach the fields behind the checksum. A State that loads is stepped on its model.
#include <zlib.h>

#include "dem/step.h"
#include "fuzz_support.h"
#include "heap_model.h"
#include "scene/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  static const dem::Model model = fuzz::heap_model();
  if (size == 0) return 0;
  std::string bytes(fuzz::as_text(data + 1, size - 1));
  if (data[0] & 1) {
    const auto crc = static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()),
                                                      static_cast<uInt>(bytes.size())));
    bytes.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  }
  const auto file = fuzz::write_input(fuzz::work_dir() / "input.ckpt", bytes);
  fuzz::accept_or_refuse([&] {
    dem::State state = scene::load_checkpoint(file, fuzz::kHeapModelHash);
    scene::check_checkpoint_fits_model(state, model, file);
    try {
      for (int i = 0; i < 3; ++i) dem::step(model, state);
    } catch (const dem::SimulationError&) {  // a state that blows up: the run's exit 4
    }
  });
  return 0;
}
