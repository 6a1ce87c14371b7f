// JSON the tool writes (run.json, pile.json, reports, bench --json) and reads back
// (run.json): nlohmann::json, with objects that keep their keys in insertion order.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace scene {

using Json = nlohmann::ordered_json;

// indent 0: one line; otherwise pretty-printed with that many spaces. Numbers read back
// exactly, non-finite ones are null (JSON has no inf or nan), and bytes that are not
// UTF-8 (a path in another encoding) become U+FFFD instead of failing the whole file.
std::string json_text(const Json& value, int indent = 2);

// nlohmann's message without its "[json.exception.parse_error.101] " prefix
std::string json_error_text(const nlohmann::json::exception& e);

// the file parsed; InputError "FILE: cannot open the file" or "FILE: not valid JSON: parse
// error at line L, column C: ..."
Json read_json_file(const std::filesystem::path& file);

}  // namespace scene
