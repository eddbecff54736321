#include "io/json_writer.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace wavesph {

JsonWriter& JsonWriter::next() {
  if (!counts_.empty()) {
    out_ += counts_.back()++ ? ",\n" : "\n";
    out_.append(2 * counts_.size(), ' ');
  } else if (!out_.empty()) {
    throw std::logic_error("JsonWriter: a second root value");
  }
  return *this;
}

JsonWriter& JsonWriter::key_then(std::string_view key) {
  next().string(key);
  out_ += ": ";
  return *this;
}

JsonWriter& JsonWriter::open(std::string_view key, char bracket) {
  if (key.empty())
    next();
  else
    key_then(key);
  out_ += bracket;
  counts_.push_back(0);
  return *this;
}

JsonWriter& JsonWriter::close(char bracket) {
  if (counts_.empty()) throw std::logic_error("JsonWriter: nothing to close");
  const bool any = counts_.back() > 0;
  counts_.pop_back();
  if (any) {
    out_ += '\n';
    out_.append(2 * counts_.size(), ' ');
  }
  out_ += bracket;
  return *this;
}

JsonWriter& JsonWriter::begin_object(std::string_view key) { return open(key, '{'); }
JsonWriter& JsonWriter::end_object() { return close('}'); }
JsonWriter& JsonWriter::begin_array(std::string_view key) { return open(key, '['); }
JsonWriter& JsonWriter::end_array() { return close(']'); }

JsonWriter& JsonWriter::number(double v) { return raw(std::isfinite(v) ? fmt::format("{}", v) : "null"); }

JsonWriter& JsonWriter::string(std::string_view v) {
  out_ += '"';
  for (const char c : v) {
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\t': out_ += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out_ += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out_ += c;
    }
  }
  out_ += '"';
  return *this;
}

JsonWriter& JsonWriter::raw(std::string_view v) {
  out_ += v;
  return *this;
}

std::string JsonWriter::str() const {
  if (!counts_.empty()) throw std::logic_error("JsonWriter: a container is still open");
  return out_ + "\n";
}

}  // namespace wavesph
