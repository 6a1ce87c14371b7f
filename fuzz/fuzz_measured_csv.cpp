// The measured record: its CSV, its metadata, and the checks that join them
// (analysis::validate_measured). Input: the CSV, then optionally a line "---meta---"
// and the metadata's YAML.
#include <sstream>

#include "analysis/measured_data.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  constexpr std::string_view kSplit = "\n---meta---\n";
  const size_t split = text.find(kSplit);
  const std::string csv(text.substr(0, split));
  fuzz::accept_or_refuse([&] {
    std::istringstream in(csv);
    analysis::MeasuredCsv parsed = analysis::parse_measured_csv(in, "fuzz.csv");
    if (split == std::string_view::npos) return;
    const analysis::MeasuredMetadata meta =
        analysis::parse_measured_metadata(std::string(text.substr(split + kSplit.size())), "fuzz.meta.yaml");
    analysis::validate_measured(std::move(parsed), meta);
  });
  return 0;
}
