#include "io/plots.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string_view>

#include <fmt/format.h>

#include "io/analyze_plots_script.hpp"

extern char** environ;

namespace wavesph {

namespace {

// Runs `interpreter - args…` with `script` on its standard input; its exit status, or -1 if it could not run.
int run_script(const std::string& interpreter, const std::vector<std::string>& args, std::string_view script) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  std::vector<std::string> words{interpreter, "-"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, interpreter.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    return -1;
  }
  // An interpreter that exits before reading its script must not kill us with SIGPIPE.
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);
  for (std::size_t done = 0; done < script.size();) {
    const ssize_t n = write(fds[1], script.data() + done, script.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  close(fds[1]);
  sigaction(SIGPIPE, &old, nullptr);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string draw_plots(const std::vector<std::string>& run_dirs, const std::string& sweep_dir) {
  const char* env = std::getenv("WAVESPH_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (access(python.c_str(), X_OK) != 0) {
    return fmt::format(
        "plots skipped: no {} (the report's tables are complete; scripts/analyze_plots.py draws the "
        "plots later)",
        python);
  }
  std::vector<std::string> args = run_dirs;
  if (!sweep_dir.empty()) args.insert(args.end(), {"--sweep", sweep_dir});
  const int status = run_script(python, args, kAnalyzePlotsScript);
  if (status == 0) return "";
  return fmt::format("plots incomplete: analyze_plots.py under {} {} (the report's tables are complete)", python,
                     status < 0 ? std::string("could not run") : fmt::format("exited with status {}", status));
}

}  // namespace wavesph
