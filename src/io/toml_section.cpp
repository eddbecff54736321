#include "io/toml_section.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph {

namespace {
std::string_view type_name(toml::node_type t) {
  switch (t) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}
}  // namespace

TomlSection::TomlSection(toml::table& table, std::string path, std::string file)
    : table_(table), path_(std::move(path)), file_(std::move(file)) {}

std::string TomlSection::full(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

std::string TomlSection::location(const toml::source_region& src) const {
  const std::string origin = src.path ? *src.path : file_;
  if (origin.rfind("--set", 0) == 0) return origin;  // a command-line override names itself
  if (src.begin.line == 0) return origin;
  return fmt::format("{}:{}:{}", origin, src.begin.line, src.begin.column);
}

std::string TomlSection::where() const { return location(table_.source()); }

std::string TomlSection::where(std::string_view key) const {
  const toml::node* n = table_.get(key);
  return location(n ? n->source() : table_.source());
}

void TomlSection::fail(std::string_view key, std::string_view reason) const {
  throw InputError(fmt::format("{}: {}: {}", where(key), full(key), reason));
}

toml::node* TomlSection::lookup(std::string_view key, bool required) {
  read_.emplace_back(key);
  toml::node* n = table_.get(key);
  if (!n && required) fail(key, "missing (required key)");
  return n;
}

double TomlSection::real(std::string_view key, std::optional<double> fallback) {
  toml::node* n = lookup_or_default(key, fallback);
  if (!n) return *fallback;
  double v;
  if (auto f = n->as_floating_point()) {
    v = f->get();
  } else if (auto i = n->as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    fail(key, fmt::format("must be a number, not {}", type_name(n->type())));
  }
  if (!std::isfinite(v)) fail(key, "must be a finite number");
  return v;
}

std::optional<double> TomlSection::optional_real(std::string_view key) {
  if (!table_.contains(key)) {
    read_.emplace_back(key);
    return std::nullopt;
  }
  return real(key);
}

std::int64_t TomlSection::integer(std::string_view key, std::optional<std::int64_t> fallback) {
  toml::node* n = lookup_or_default(key, fallback);
  if (!n) return *fallback;
  if (auto i = n->as_integer()) return i->get();
  fail(key, fmt::format("must be an integer, not {}", type_name(n->type())));
}

bool TomlSection::flag(std::string_view key, std::optional<bool> fallback) {
  toml::node* n = lookup_or_default(key, fallback);
  if (!n) return *fallback;
  if (auto b = n->as_boolean()) return b->get();
  fail(key, fmt::format("must be true or false, not {}", type_name(n->type())));
}

std::string TomlSection::text(std::string_view key, std::optional<std::string> fallback) {
  toml::node* n = lookup_or_default(key, fallback);
  if (!n) return *fallback;
  if (auto s = n->as_string()) return s->get();
  fail(key, fmt::format("must be a string, not {}", type_name(n->type())));
}

std::string TomlSection::choice(std::string_view key, std::span<const std::string_view> options,
                                std::optional<std::string_view> fallback) {
  const std::string v = text(key, fallback ? std::optional<std::string>(std::string(*fallback)) : std::nullopt);
  if (std::find(options.begin(), options.end(), v) == options.end()) {
    std::string list;
    for (std::string_view o : options) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", o);
    fail(key, fmt::format("unknown value \"{}\" (expected one of {})", v, list));
  }
  return v;
}

void TomlSection::upgrade_flag(std::string_view key, std::string_view if_true, std::string_view if_false) {
  toml::node* n = table_.get(key);
  if (!n || !n->is_boolean()) return;
  const bool on = n->value<bool>().value();
  table_.insert_or_assign(key, std::string(on ? if_true : if_false));
}

Point TomlSection::point(std::string_view key) {
  toml::node* n = lookup(key, true);
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number()) {
    fail(key, "must be a point [x, z] of two numbers");
  }
  const Point p{(*a)[0].value<double>().value(), (*a)[1].value<double>().value()};
  if (!std::isfinite(p[0]) || !std::isfinite(p[1])) fail(key, "must be finite");
  return p;
}

std::vector<Point> TomlSection::points(std::string_view key, std::size_t min_count) {
  toml::node* n = lookup(key, true);
  const toml::array* a = n->as_array();
  if (!a) fail(key, fmt::format("must be an array of points [[x, z], ...], not {}", type_name(n->type())));
  std::vector<Point> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::array* p = (*a)[i].as_array();
    if (!p || p->size() != 2 || !(*p)[0].is_number() || !(*p)[1].is_number()) {
      fail(key, fmt::format("point {} must be [x, z], two numbers", i + 1));
    }
    out.push_back({(*p)[0].value<double>().value(), (*p)[1].value<double>().value()});
    if (!std::isfinite(out.back()[0]) || !std::isfinite(out.back()[1])) {
      fail(key, fmt::format("point {} must be finite", i + 1));
    }
  }
  if (out.size() < min_count) fail(key, fmt::format("needs at least {} points, has {}", min_count, out.size()));
  return out;
}

TomlSection TomlSection::table(std::string_view key, bool required) {
  toml::node* n = lookup(key, required);
  if (!n) {
    table_.insert(key, toml::table{});
    n = table_.get(key);
  }
  toml::table* t = n->as_table();
  if (!t) fail(key, fmt::format("must be a table, not {}", type_name(n->type())));
  return TomlSection(*t, full(key), file_);
}

std::vector<TomlSection> TomlSection::tables(std::string_view key, bool required) {
  toml::node* n = lookup(key, required);
  std::vector<TomlSection> out;
  if (!n) return out;
  toml::array* a = n->as_array();
  if (!a) fail(key, fmt::format("must be an array of tables [[{}]], not {}", full(key), type_name(n->type())));
  if (required && a->empty()) fail(key, "needs at least one entry");
  for (std::size_t i = 0; i < a->size(); ++i) {
    toml::table* t = (*a)[i].as_table();
    if (!t) fail(key, fmt::format("entry {} must be a table", i + 1));
    out.emplace_back(*t, fmt::format("{}[{}]", full(key), i), file_);
  }
  return out;
}

void TomlSection::finish() const {
  for (auto&& [k, v] : table_) {
    if (std::find(read_.begin(), read_.end(), k.str()) == read_.end()) {
      throw InputError(fmt::format("{}: {}: unknown key", location(v.source()), full(k.str())));
    }
  }
}

void apply_override(toml::table& root, std::string_view assignment) {
  const std::string origin = fmt::format("--set {}", assignment);
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError(fmt::format("{}: expected section.key=value", origin));
  }
  const std::string path(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  // Walk to the parent table, creating missing tables (the schema check refuses unknown ones later).
  toml::table* t = &root;
  std::size_t start = 0;
  std::string key;
  while (true) {
    const std::size_t dot = path.find('.', start);
    key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw InputError(fmt::format("{}: empty key in '{}'", origin, path));
    if (dot == std::string::npos) break;
    // "wall[1]": element 1 (counting from 0, as errors name them) of the array of tables [[…wall]].
    const std::size_t bracket = key.find('[');
    if (bracket != std::string::npos && bracket > 0 && key.back() == ']') {
      const std::string name = key.substr(0, bracket), index_text = key.substr(bracket + 1, key.size() - bracket - 2);
      toml::array* arr = t->get(name) ? t->get(name)->as_array() : nullptr;
      // An index too large for size_t is past the end like any other.
      std::size_t index = 0;
      const char* end = index_text.data() + index_text.size();
      const auto [stop, err] = std::from_chars(index_text.data(), end, index);
      const bool numeric = !index_text.empty() && stop == end && err == std::errc{};
      if (!arr || !numeric || index >= arr->size() || !(*arr)[index].is_table()) {
        throw InputError(fmt::format("{}: '{}' names no table: {} has {} [[{}]] entries (counted from 0)", origin,
                                     path.substr(0, dot), name, arr ? arr->size() : 0, name));
      }
      t = (*arr)[index].as_table();
      start = dot + 1;
      continue;
    }
    toml::node* child = t->get(key);
    if (!child) {
      t->insert(key, toml::table{});
      child = t->get(key);
    }
    if (!child->is_table()) {
      throw InputError(
          fmt::format("{}: '{}' is not a table (an entry of an array of tables is named "
                      "like geometry.wall[0])",
                      origin, path.substr(0, dot)));
    }
    t = child->as_table();
    start = dot + 1;
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, origin);
  } catch (const toml::parse_error&) {
    // A bare word (kernel=wendland_c2): take it as a string, its quotes, backslashes and control
    // characters escaped.
    std::string quoted = "\"";
    for (char ch : value) {
      if (ch == '"' || ch == '\\') {
        quoted += '\\';
        quoted += ch;
      } else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
        quoted += fmt::format("\\u{:04X}", static_cast<unsigned char>(ch));
      } else {
        quoted += ch;
      }
    }
    try {
      parsed = toml::parse("v = " + quoted + "\"", origin);
    } catch (const toml::parse_error& e) {
      throw InputError(fmt::format("{}: the value is neither TOML nor a word: {}", origin, e.description()));
    }
  }
  parsed.get("v")->visit([&](auto&& node) { t->insert_or_assign(key, std::move(node)); });
}

}  // namespace wavesph
