// Checkpoints (DESIGN.md §6; STYLE.md "Case files, outputs, checkpoints"; SWIFT's restart discipline):
// one HDF5 file DIR/checkpoints/checkpoint_<step>.h5 per checkpoint holding
//   /signature, /format, /build_id, /case   what wrote it and the fully resolved case (text)
//   /particles/<field>                      every kState field of the particle store, from the field list
//   /state/<name>                           every named value of the visit lists (clock, solver, observer)
// Every dataset is chunked with HDF5's Fletcher-32 filter (a 4-byte checksum per chunk, checked on read:
// HDF Group, "Error-detecting code and test for Fletcher32 checksum", EDC_spec) and carries an attribute
// `fnv1a64`, the FNV-1a hash of its bytes, checked after reading. The whole file is checked first: its
// 512-byte HDF5 user block holds the signature, the format, the file's length and an FNV-1a hash of the
// rest (a truncated, extended or corrupted file is refused before HDF5 parses it; HDF5 1.10 can crash on
// damaged metadata, which its default object formats do not checksum).
//
// Atomic: built in memory (io/hdf5_util.hpp MemoryFile), written to checkpoint_<step>.h5.tmp in the same
// directory, fsynced, renamed, then the directory fsynced; only then are all but the newest `keep`
// removed. A kill at any instant leaves the previous checkpoints as they were; a full disk fails the
// write with the system's reason and leaves them too.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/particles.hpp"
#include "core/stepper.hpp"
#include "io/build_id.hpp"

namespace wavesph {

inline constexpr std::uint64_t kCheckpointFormat = 3;  // bump when the layout or a name changes

// A checkpoint that cannot be used. `incompatible`: written by another build or format (valid, but not
// for this executable); otherwise it is damaged (truncated, corrupted, not a checkpoint).
struct CheckpointError : InputError {
  CheckpointError(const std::string& what, bool incompatible_) : InputError(what), incompatible(incompatible_) {}
  bool incompatible;
};

// Calls v.value(...) / v.values(...) for every named state value.
using StateVisit = std::function<void(StateVisitor&)>;

// Writes DIR/checkpoints/checkpoint_<step>.h5 (see above) and returns its path. Throws OutputError with
// the cause (e.g. "No space left on device"); the temporary file is removed and earlier checkpoints are
// untouched.
// What a checkpoint says wrote it; another than this build's only in the tests of the refusal (and, with
// `omit_field`, of a layout without one of this build's particle fields).
struct CheckpointIdentity {
  std::string build = build_id();
  std::uint64_t format = kCheckpointFormat;
  std::string_view omit_field = {};
};
std::string write_checkpoint(const std::string& dir, std::uint64_t step, const Particles& s,
                             const std::string& case_text, const StateVisit& visit, int keep,
                             const CheckpointIdentity& identity = {});

// Writes the length and checksum of the user block for the bytes `image` holds (an image of fewer than 512
// bytes is left as it is): what a write does last; the fuzz harness seals mutated files with it.
void seal_checkpoint_image(std::span<char> image);

// Removes the temporary files a kill during a write left in DIR/checkpoints and DIR/snapshots.
void remove_temporary_files(const std::string& dir);

// Which writers a read accepts. kSame: only this build (a restart that continues with the same bits as an
// uninterrupted run). kAny: any build of this format (continuing a long run after an upgrade or a rebuild;
// the bits then differ from an uninterrupted run of either build wherever the builds compute differently).
enum class BuildCheck { kSame, kAny };

// A checkpoint read back whole: every dataset read and its checksums verified.
class Checkpoint {
 public:
  // Throws CheckpointError naming the file and the reason.
  static Checkpoint read(const std::string& path, BuildCheck builds = BuildCheck::kSame);

  const std::string& path() const { return path_; }
  const std::string& build() const { return build_; }  // the build that wrote it
  const std::string& case_text() const { return case_text_; }
  Particles& particles() { return particles_; }
  // Assigns every value the visit names; throws CheckpointError (incompatible) for a name it lacks.
  void restore(const StateVisit& visit) const;

 private:
  friend class CheckpointReader;
  std::string path_, build_, case_text_;
  Particles particles_;
  std::map<std::string, std::vector<double>, std::less<>> reals_;
  std::map<std::string, std::vector<std::uint64_t>, std::less<>> counts_;
};

// The checkpoint files of DIR (DIR/checkpoints/checkpoint_*.h5), newest (highest step) first.
std::vector<std::string> list_checkpoints(const std::string& dir);

// The newest checkpoint of DIR that reads back whole; `warn` is told of each damaged one skipped (and
// renamed *.h5.damaged, out of the list and of the count kept). Throws
// CheckpointError when there is none, or when the newest readable one is from another format or (unless
// `builds` is kAny) another build.
Checkpoint newest_valid_checkpoint(const std::string& dir, const std::function<void(const std::string&)>& warn,
                                   BuildCheck builds = BuildCheck::kSame);

}  // namespace wavesph
