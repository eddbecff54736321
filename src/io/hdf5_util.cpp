#include "io/hdf5_util.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph::hdf5 {

std::string error_cause() {
  std::string cause;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        if (e->desc) *static_cast<std::string*>(out) = e->desc;  // downward: the last is the innermost
        return 0;
      },
      &cause);
  // The POSIX driver says "..., errno = 28, error message = 'No space left on device', ...": keep that.
  const std::size_t at = cause.find("error message = '");
  if (at != std::string::npos) {
    const std::size_t b = at + 17, e = cause.find('\'', b);
    cause = cause.substr(b, e == std::string::npos ? std::string::npos : e - b);
  }
  return cause;
}

MemoryFile::MemoryFile(std::string path, std::string what, std::size_t userblock)
    : path_(std::move(path)), what_(std::move(what)), userblock_(userblock) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  check(H5Pset_fapl_core(fapl.id, std::size_t{1} << 20, 0) >= 0, "file access properties");
  const Handle fcpl{H5Pcreate(H5P_FILE_CREATE), H5Pclose};
  check(userblock == 0 || H5Pset_userblock(fcpl.id, userblock) >= 0, "user block");
  file_ = H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, fcpl.id, fapl.id);
  check(file_ >= 0, "create");
}

MemoryFile::~MemoryFile() {
  if (file_ >= 0) H5Fclose(file_);
}

void MemoryFile::check(bool ok, const char* step) const {
  if (ok) return;
  const std::string cause = error_cause();
  throw OutputError(
      fmt::format("cannot write {} {}: {} failed{}{}", what_, path_, step, cause.empty() ? "" : ": ", cause));
}

namespace {

// Writes all of `data` to `fd`; false with errno set on failure.
bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// A crash at a chosen instant of a durable commit, for the checkpoint tests (a kill at any instant leaves a
// valid checkpoint): WAVESPH_CRASH_IN_COMMIT="N:STAGE" sends SIGKILL to this process in its N-th durable
// commit (from 1) at STAGE: `write` (half of the temporary file written), `rename` (the temporary file
// complete and synced, not yet renamed) or `directory` (renamed, the directory not yet synced). Unset: nothing.
void crash_point(const char* stage) {
  static const char* spec = std::getenv("WAVESPH_CRASH_IN_COMMIT");
  static int commits = 0;
  if (!spec) return;
  if (std::strcmp(stage, "write") == 0) ++commits;  // every commit passes `write` first
  const char* colon = std::strchr(spec, ':');
  if (colon && std::atoi(spec) == commits && std::strcmp(colon + 1, stage) == 0) std::raise(SIGKILL);
}

}  // namespace

void MemoryFile::commit(bool durable, const std::function<void(std::span<char> image)>& sign) {
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0, "flush");
  const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
  check(size > 0, "file image");
  // The image starts at the superblock: the user block goes in front of it.
  std::vector<char> image(userblock_ + static_cast<std::size_t>(size));
  check(H5Fget_file_image(file_, image.data() + userblock_, static_cast<std::size_t>(size)) == size, "file image");
  H5Fclose(file_);
  file_ = -1;
  if (sign) sign(image);

  const std::string tmp = path_ + ".tmp";
  const auto fail = [&](const char* step) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw OutputError(fmt::format("cannot write {} {}: {} failed: {}", what_, path_, step, std::strerror(err)));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) fail("open");
  const std::size_t half = durable ? image.size() / 2 : image.size();
  bool ok = write_all(fd, image.data(), half);
  if (durable) crash_point("write");
  ok = ok && write_all(fd, image.data() + half, image.size() - half);
  const char* step = "write";
  if (ok && durable) {
    ok = ::fsync(fd) == 0;
    step = "fsync";
  }
  const int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    step = "close";
  } else {
    errno = err;
  }
  if (!ok) fail(step);
  if (durable) crash_point("rename");
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) fail("rename");
  if (durable) {
    crash_point("directory");
    const std::string dir = std::filesystem::path(path_).parent_path().string();
    const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (dfd < 0 || ::fsync(dfd) != 0) {
      const int e = errno;
      if (dfd >= 0) ::close(dfd);
      throw OutputError(
          fmt::format("cannot write {} {}: fsync of its directory failed: {}", what_, path_, std::strerror(e)));
    }
    ::close(dfd);
  }
}

}  // namespace wavesph::hdf5
