// A small JSON writer for the reports: nested objects and arrays, indented two spaces. Numbers are printed
// in the shortest form that reads back to the same double; NaN and infinities (a statistic over no values)
// become null. Strings are escaped (RFC 8259, §7).
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace wavesph {

class JsonWriter {
 public:
  // Containers: as the value of `key` in an object, or (without a key) as the root or an array element.
  JsonWriter& begin_object(std::string_view key = {});
  JsonWriter& end_object();
  JsonWriter& begin_array(std::string_view key = {});
  JsonWriter& end_array();

  // A member of the current object.
  JsonWriter& field(std::string_view key, double v) { return key_then(key).number(v); }
  JsonWriter& field(std::string_view key, std::string_view v) { return key_then(key).string(v); }
  JsonWriter& field(std::string_view key, const char* v) { return field(key, std::string_view(v)); }
  JsonWriter& field(std::string_view key, const std::string& v) { return field(key, std::string_view(v)); }
  template <std::integral T>
  JsonWriter& field(std::string_view key, T v) {
    return key_then(key).integer(v);
  }
  JsonWriter& null_field(std::string_view key) { return key_then(key).raw("null"); }

  // An element of the current array.
  JsonWriter& item(double v) { return next().number(v); }
  JsonWriter& item(std::string_view v) { return next().string(v); }

  // The document, with a final newline; the containers must be closed.
  std::string str() const;

 private:
  template <std::integral T>
  JsonWriter& integer(T v) {
    if constexpr (std::same_as<T, bool>)
      return raw(v ? "true" : "false");
    else
      return raw(std::to_string(v));
  }
  JsonWriter& key_then(std::string_view key);  // the separator, indentation and "key": of a member
  JsonWriter& next();                          // the separator and indentation of an element
  JsonWriter& number(double v);
  JsonWriter& string(std::string_view v);
  JsonWriter& raw(std::string_view v);
  JsonWriter& open(std::string_view key, char bracket);
  JsonWriter& close(char bracket);

  std::string out_;
  std::vector<std::size_t> counts_;  // elements written in each open container
};

}  // namespace wavesph
