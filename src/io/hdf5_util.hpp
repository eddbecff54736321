// Small helpers of the HDF5 C API shared by snapshots and checkpoints (internal to src/io).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>

namespace wavesph::hdf5 {

// The HDF5 memory type of a field's element type; an enum's is its underlying integer's (Kind: a byte).
template <class T>
hid_t native_type() {
  if constexpr (std::is_enum_v<T>) return native_type<std::underlying_type_t<T>>();
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

// Closes an HDF5 handle at scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id >= 0) close(id);
  }
};

// An HDF5 file built in memory (the core driver without a backing store) and written to disk by
// `commit` with plain POSIX calls: HDF5 itself never meets a full disk (HDF5 1.10 keeps a file whose
// close failed and crashes on it at exit), and a write error is the system's, reported with errno.
class MemoryFile {
 public:
  // `what`: how errors name the file ("snapshot", "checkpoint"). The default (earliest) object formats:
  // with the 1.8+ ones (whose metadata carries checksums) the image taken before the close does not
  // read back in HDF5 1.10 ("incorrect metadata checksum").
  // `userblock`: bytes reserved at the start of the file for the caller (H5Pset_userblock: a power of
  // two ≥ 512, or 0), filled by commit's `sign`.
  MemoryFile(std::string path, std::string what, std::size_t userblock = 0);
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  ~MemoryFile();
  hid_t id() const { return file_; }

  // Throws OutputError "cannot write <what> <path>: <step> failed: <cause>" unless ok.
  void check(bool ok, const char* step) const;
  // Writes the image to path.tmp, then (durable: fsync) renames it onto path (durable: fsync of the
  // directory). On failure the temporary file is removed and OutputError thrown; path is untouched.
  // `sign` may fill the user block, given the whole image.
  void commit(bool durable, const std::function<void(std::span<char> image)>& sign = {});

 private:
  std::string path_, what_;
  std::size_t userblock_;
  hid_t file_ = -1;
};

// The innermost message of HDF5's error stack (for a write: the system's reason, e.g. "No space left
// on device"), or "" when the stack is empty. Call it right after the failing call: the next API call
// clears the stack.
std::string error_cause();

}  // namespace wavesph::hdf5
