// A run's log (DIR/log.txt): every line appended and flushed at once, and echoed on the console if asked.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph {

class RunLog {
 public:
  RunLog(const std::string& path, std::FILE* console) : out_(path, std::ios::app), console_(console) {
    if (!out_) throw OutputError(fmt::format("cannot open {}", path));
  }
  void line(const std::string& s, bool echo = true) {
    out_ << s << '\n';
    out_.flush();
    if (echo && console_) std::fprintf(console_, "%s\n", s.c_str());
  }

 private:
  std::ofstream out_;
  std::FILE* console_;
};

}  // namespace wavesph
