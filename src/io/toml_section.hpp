// Schema-checked reading of one TOML table: every read names its key, every default is written back
// into the table (so the table becomes the fully resolved case), and `finish()` refuses keys nobody
// read. Every error is one line: "FILE:LINE:COL: section.key: reason".
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace wavesph {

using Point = std::array<double, 2>;

class TomlSection {
 public:
  // `path` is the dotted name of the table ("" for the root), `file` the case file's name.
  TomlSection(toml::table& table, std::string path, std::string file);

  double real(std::string_view key, std::optional<double> fallback = std::nullopt);
  std::int64_t integer(std::string_view key, std::optional<std::int64_t> fallback = std::nullopt);
  bool flag(std::string_view key, std::optional<bool> fallback = std::nullopt);
  std::string text(std::string_view key, std::optional<std::string> fallback = std::nullopt);
  std::string choice(std::string_view key, std::span<const std::string_view> options,
                     std::optional<std::string_view> fallback = std::nullopt);
  std::optional<double> optional_real(std::string_view key);
  // A key that earlier versions wrote as a boolean and that is now a choice: true and false become the
  // named values in place, so that the resolved case of an older run (its case.toml) still reads.
  void upgrade_flag(std::string_view key, std::string_view if_true, std::string_view if_false);
  Point point(std::string_view key);
  std::vector<Point> points(std::string_view key, std::size_t min_count);
  bool has(std::string_view key) const { return table_.contains(key); }
  bool is_text(std::string_view key) const {
    const toml::node* n = table_.get(key);
    return n && n->is_string();
  }

  // A sub-table; a missing optional one is created empty (so its defaults appear in the resolved case).
  TomlSection table(std::string_view key, bool required = false);
  // An array of tables ([[section.key]]); each element is named "section.key[i]".
  std::vector<TomlSection> tables(std::string_view key, bool required);

  // Refuses the first key of this table that was not read.
  void finish() const;

  // Throws InputError located at `key` (or at the table when the key is absent).
  [[noreturn]] void fail(std::string_view key, std::string_view reason) const;
  void check(bool ok, std::string_view key, std::string_view reason) const {
    if (!ok) fail(key, reason);
  }
  // Location of this table: "FILE:LINE" (or "FILE" when TOML gives no line).
  std::string where() const;
  // Location of `key` (of the table when the key is absent), as errors name it.
  std::string where(std::string_view key) const;
  const std::string& path() const { return path_; }

 private:
  toml::node* lookup(std::string_view key, bool required);
  // The key's node; when it is absent, the fallback is written into the table (so the resolved case
  // holds it) and nullptr returned. Without a fallback the key is required.
  template <class T>
  toml::node* lookup_or_default(std::string_view key, const std::optional<T>& fallback) {
    toml::node* n = lookup(key, !fallback);
    if (!n) table_.insert(key, *fallback);
    return n;
  }
  std::string full(std::string_view key) const;
  std::string location(const toml::source_region& src) const;

  toml::table& table_;
  std::string path_;
  std::string file_;
  std::vector<std::string> read_;
};

// Applies "section.key=value" to the root table (the value parsed as TOML, else taken as a string).
void apply_override(toml::table& root, std::string_view assignment);

}  // namespace wavesph
