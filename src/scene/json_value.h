// A small JSON value for metadata files (run.json): null, booleans, numbers, strings,
// arrays and objects that keep their keys in insertion order. Writing only.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace scene {

class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Object = std::vector<std::pair<std::string, JsonValue>>;

  JsonValue() = default;  // null
  JsonValue(bool b) : value_(b) {}
  JsonValue(double d) : value_(d) {}
  JsonValue(int i) : value_(static_cast<std::int64_t>(i)) {}
  JsonValue(std::int64_t i) : value_(i) {}
  JsonValue(std::uint64_t i) : value_(static_cast<std::int64_t>(i)) {}
  JsonValue(const char* s) : value_(std::string(s)) {}
  JsonValue(std::string s) : value_(std::move(s)) {}
  JsonValue(Array a) : value_(std::move(a)) {}

  static JsonValue object() {
    JsonValue v;
    v.value_ = Object{};
    return v;
  }
  static JsonValue array(std::initializer_list<JsonValue> items = {}) { return JsonValue(Array(items)); }

  // object: sets key (replacing an earlier value); returns *this for chaining
  JsonValue& set(const std::string& key, JsonValue value);
  // array: appends
  JsonValue& push(JsonValue value);

  // indent 0: one line; otherwise pretty-printed with that many spaces
  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int depth) const;
  std::variant<std::monostate, bool, double, std::int64_t, std::string, Array, Object> value_;
};

// s as a JSON string literal, quotes included
std::string json_quote(const std::string& s);

}  // namespace scene
