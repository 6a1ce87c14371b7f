#include "scene/json_file.h"

#include <fstream>
#include <sstream>

#include "scene/input_error.h"

namespace scene {

std::string json_text(const Json& value, int indent) {
  return value.dump(indent > 0 ? indent : -1, ' ', false, Json::error_handler_t::replace);
}

std::string json_error_text(const nlohmann::json::exception& e) {
  const std::string what = e.what();
  const std::size_t end_of_tag = what.rfind("] ", what.find(' '));
  return what.rfind("[json.exception.", 0) == 0 && end_of_tag != std::string::npos ? what.substr(end_of_tag + 2) : what;
}

Json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return Json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not valid JSON: " + json_error_text(e));
  }
}

}  // namespace scene
