#include "io/checkpoint.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>

#include <fmt/format.h>

#include "io/hdf5_util.hpp"

namespace fs = std::filesystem;

namespace wavesph {

namespace {

using hdf5::Handle;
using hdf5::native_type;

constexpr std::string_view kSignature = "wavesph checkpoint";

// FNV-1a, 64 bits (Fowler, Noll, Vo; the IETF draft "The FNV non-cryptographic hash algorithm").
std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t h = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

// The user block (the file's first 512 bytes, which HDF5 leaves to its user): the signature, the format,
// the file's length and the FNV-1a hash of the block's first 48 bytes and of everything after it. Checked
// before HDF5 reads anything, so a damaged file never reaches HDF5's parser (which can crash on one).
constexpr std::size_t kUserBlock = 512, kSignedBytes = 48;

std::uint64_t image_hash(std::span<const char> image) {
  return fnv1a64(image.data() + kUserBlock, image.size() - kUserBlock, fnv1a64(image.data(), kSignedBytes));
}

}  // namespace

void seal_checkpoint_image(std::span<char> image) {
  if (image.size() < kUserBlock) return;
  const std::uint64_t length = image.size();
  std::memcpy(image.data() + 40, &length, 8);
  const std::uint64_t h = image_hash(image);
  std::memcpy(image.data() + kSignedBytes, &h, 8);
}

namespace {

void sign_image(std::span<char> image, std::uint64_t format) {
  std::memset(image.data(), 0, kUserBlock);
  std::memcpy(image.data(), kSignature.data(), kSignature.size());
  std::memcpy(image.data() + 32, &format, 8);
  seal_checkpoint_image(image);
}

// Why `image` is not a whole checkpoint as signed, or "".
std::string image_damage(std::span<const char> image) {
  if (image.size() < kUserBlock) return fmt::format("truncated ({} bytes)", image.size());
  if (std::string_view(image.data(), kSignature.size()) != kSignature) return "not a wavesph checkpoint (signature)";
  std::uint64_t length = 0, stored = 0;
  std::memcpy(&length, image.data() + 40, 8);
  std::memcpy(&stored, image.data() + kSignedBytes, 8);
  if (length != image.size()) {
    return fmt::format("truncated or extended: {} bytes, written with {}", image.size(), length);
  }
  if (image_hash(image) != stored) return "corrupted: the file's checksum does not match";
  return "";
}

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// Writes the datasets of one file (the writing StateVisitor).
class Writer final : public StateVisitor {
 public:
  Writer(const std::string& path, std::uint64_t format) : file_(path, "checkpoint", kUserBlock), format_(format) {
    lcpl_ = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl_, 1);
  }
  ~Writer() override {
    if (lcpl_ >= 0) H5Pclose(lcpl_);
  }

  template <class T>
  void array(const std::string& name, std::span<const T> v) {
    const hsize_t n = v.size(), chunk = std::clamp<hsize_t>(n, 1, hsize_t{1} << 20);
    Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
    Handle dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
    H5Pset_obj_track_times(dcpl.id, 0);
    file_.check(H5Pset_chunk(dcpl.id, 1, &chunk) >= 0 && H5Pset_fletcher32(dcpl.id) >= 0, "dataset properties");
    Handle ds{H5Dcreate2(file_.id(), name.c_str(), native_type<T>(), space.id, lcpl_, dcpl.id, H5P_DEFAULT), H5Dclose};
    file_.check(ds.id >= 0, "dataset create");
    if (n > 0)
      file_.check(H5Dwrite(ds.id, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0, "dataset write");
    const std::uint64_t h = fnv1a64(v.data(), v.size_bytes());
    Handle aspace{H5Screate(H5S_SCALAR), H5Sclose};
    Handle attr{H5Acreate2(ds.id, "fnv1a64", H5T_NATIVE_UINT64, aspace.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    file_.check(attr.id >= 0 && H5Awrite(attr.id, H5T_NATIVE_UINT64, &h) >= 0, "hash attribute");
  }

  void value(std::string_view name, double& v) override { array<double>(state(name), {&v, 1}); }
  void value(std::string_view name, std::uint64_t& v) override { array<std::uint64_t>(state(name), {&v, 1}); }
  void value(std::string_view name, bool& v) override {
    const std::uint64_t u = v ? 1 : 0;
    array<std::uint64_t>(state(name), {&u, 1});
  }
  void values(std::string_view name, std::vector<double>& v) override { array<double>(state(name), v); }

  void commit() {
    file_.commit(true, [this](std::span<char> image) { sign_image(image, format_); });
  }

 private:
  static std::string state(std::string_view name) { return fmt::format("state/{}", name); }
  hdf5::MemoryFile file_;
  std::uint64_t format_;
  hid_t lcpl_ = -1;
};

}  // namespace

std::string write_checkpoint(const std::string& dir, std::uint64_t step, const Particles& s,
                             const std::string& case_text, const StateVisit& visit, int keep,
                             const CheckpointIdentity& identity) {
  const fs::path cdir = fs::path(dir) / "checkpoints";
  std::error_code ec;
  fs::create_directories(cdir, ec);
  if (ec) throw OutputError(fmt::format("cannot create {}: {}", cdir.string(), ec.message()));
  const std::string path = (cdir / fmt::format("checkpoint_{:012}.h5", step)).string();
  Writer w(path, identity.format);
  w.array<std::uint8_t>("signature", bytes_of(kSignature));
  w.array<std::uint64_t>("format", std::span<const std::uint64_t>(&identity.format, 1));
  w.array<std::uint8_t>("build_id", bytes_of(identity.build));
  w.array<std::uint8_t>("case", bytes_of(case_text));
  s.for_each_field([&](std::string_view name, const auto& f, unsigned flags) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    if ((flags & kState) && name != identity.omit_field) w.array<T>(fmt::format("particles/{}", name), f);
  });
  visit(w);
  w.commit();  // to .tmp, fsync, rename, fsync of the directory
  const std::vector<std::string> all = list_checkpoints(dir);
  for (std::size_t i = static_cast<std::size_t>(std::max(keep, 1)); i < all.size(); ++i) fs::remove(all[i], ec);
  return path;
}

// Reads the datasets of one file back (the restoring side keeps them in maps).
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::string& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) fail("no such file", false);
    {
      std::ifstream in(path, std::ios::binary);
      image_.assign(std::istreambuf_iterator<char>(in), {});
      if (!in && !in.eof()) fail("cannot be read", false);
    }
    const std::string damage = image_damage(image_);
    if (!damage.empty()) fail(damage, false);
    file_size_ = image_.size();
    image_ = {};
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);  // the bytes just checked
    if (file_ < 0) fail(fmt::format("not a readable HDF5 file: {}", hdf5::error_cause()), false);
  }
  ~CheckpointReader() {
    if (file_ >= 0) H5Fclose(file_);
  }

  [[noreturn]] void fail(const std::string& why, bool incompatible) const {
    throw CheckpointError(fmt::format("checkpoint {}: {}", path_, why), incompatible);
  }

  template <class T>
  std::vector<T> array(const std::string& name) const {
    Handle ds{H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose};
    // The whole file passed its check: a dataset it lacks is another layout's, not damage (a checkpoint of
    // another build taken with BuildCheck::kAny is then refused, not set aside as damaged).
    if (ds.id < 0) fail(fmt::format("no dataset '{}' (written by another layout?)", name), true);
    Handle space{H5Dget_space(ds.id), H5Sclose};
    hsize_t n = 0;
    if (H5Sget_simple_extent_ndims(space.id) != 1 || H5Sget_simple_extent_dims(space.id, &n, nullptr) < 0) {
      fail(fmt::format("dataset '{}' is not one-dimensional", name), false);
    }
    if (n > file_size_ / sizeof(T))
      fail(fmt::format("dataset '{}' claims more values than the file holds", name), false);
    std::vector<T> v(n);
    if (n > 0 && H5Dread(ds.id, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
      fail(fmt::format("dataset '{}' does not read back (checksum?): {}", name, hdf5::error_cause()), false);
    }
    Handle attr{H5Aopen(ds.id, "fnv1a64", H5P_DEFAULT), H5Aclose};
    std::uint64_t h = 0;
    if (attr.id < 0 || H5Aread(attr.id, H5T_NATIVE_UINT64, &h) < 0) {
      fail(fmt::format("dataset '{}' has no hash", name), false);
    }
    if (h != fnv1a64(v.data(), v.size() * sizeof(T))) fail(fmt::format("dataset '{}' fails its checksum", name), false);
    return v;
  }
  std::string text(const std::string& name) const {
    const std::vector<std::uint8_t> b = array<std::uint8_t>(name);
    return std::string(b.begin(), b.end());
  }

  // Every dataset under /state, by the type class it was written with.
  void read_state(Checkpoint& c) const {
    std::vector<std::string> names;
    Handle g{H5Gopen2(file_, "state", H5P_DEFAULT), H5Gclose};
    if (g.id < 0) fail("no group 'state'", false);
    const auto collect = [](hid_t loc, const char* name, const H5L_info_t*, void* out) -> herr_t {
      const Handle obj{H5Oopen(loc, name, H5P_DEFAULT), H5Oclose};
      if (obj.id >= 0 && H5Iget_type(obj.id) == H5I_DATASET)
        static_cast<std::vector<std::string>*>(out)->push_back(name);
      return 0;
    };
    if (H5Lvisit(g.id, H5_INDEX_NAME, H5_ITER_INC, collect, &names) < 0) fail("cannot list 'state'", false);
    for (const std::string& n : names) {
      const std::string full = "state/" + n;
      Handle ds{H5Dopen2(file_, full.c_str(), H5P_DEFAULT), H5Dclose};
      Handle type{H5Dget_type(ds.id), H5Tclose};
      if (H5Tget_class(type.id) == H5T_FLOAT) {
        c.reals_[n] = array<double>(full);
      } else {
        c.counts_[n] = array<std::uint64_t>(full);
      }
    }
  }

 private:
  std::string path_;
  std::vector<char> image_;  // the whole file, for its check
  hid_t file_ = -1;
  std::uintmax_t file_size_ = 0;  // [B]
};

Checkpoint Checkpoint::read(const std::string& path, BuildCheck builds) try {
  const CheckpointReader r(path);
  if (r.text("signature") != kSignature) r.fail("not a wavesph checkpoint (signature)", false);
  const std::vector<std::uint64_t> format = r.array<std::uint64_t>("format");
  if (format.size() != 1 || format[0] != kCheckpointFormat) {
    r.fail(fmt::format("format {} (this build reads format {})", format.empty() ? 0 : format[0], kCheckpointFormat),
           true);
  }
  const std::string build = r.text("build_id");
  if (builds == BuildCheck::kSame && build != build_id()) {
    r.fail(fmt::format("written by build '{}', this is '{}': a restart is exact only with the same build "
                       "(`wavesph resume --any-build` continues it, without that guarantee)",
                       build, build_id()),
           true);
  }
  Checkpoint c;
  c.path_ = path;
  c.build_ = build;
  c.case_text_ = r.text("case");
  Particles& s = c.particles_;
  std::size_t n = 0;
  bool first = true;
  s.for_each_field([&](std::string_view name, auto& f, unsigned flags) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    if (!(flags & kState)) return;
    f = r.array<T>(fmt::format("particles/{}", name));
    if (!first && f.size() != n)
      r.fail(fmt::format("particles/{}: {} values for {} particles", name, f.size(), n), false);
    n = f.size();
    first = false;
  });
  s.resize(n);  // the scratch fields
  r.read_state(c);
  return c;
} catch (const std::bad_alloc&) {  // a damaged size the file-size check let through
  throw CheckpointError(fmt::format("checkpoint {}: damaged (a size beyond memory)", path), false);
}

namespace {

// Assigns the values a Checkpoint holds (the restoring StateVisitor).
class Restorer final : public StateVisitor {
 public:
  Restorer(const std::string& path, const std::map<std::string, std::vector<double>, std::less<>>& reals,
           const std::map<std::string, std::vector<std::uint64_t>, std::less<>>& counts)
      : path_(path), reals_(reals), counts_(counts) {}
  void value(std::string_view name, double& v) override { v = one(reals_, name); }
  void value(std::string_view name, std::uint64_t& v) override { v = one(counts_, name); }
  void value(std::string_view name, bool& v) override { v = one(counts_, name) != 0; }
  void values(std::string_view name, std::vector<double>& v) override { v = find(reals_, name); }

 private:
  template <class Map>
  const typename Map::mapped_type& find(const Map& m, std::string_view name) const {
    const auto it = m.find(name);
    if (it == m.end()) {
      throw CheckpointError(fmt::format("checkpoint {}: no value '{}' (written by an older layout?)", path_, name),
                            true);
    }
    return it->second;
  }
  template <class Map>
  typename Map::mapped_type::value_type one(const Map& m, std::string_view name) const {
    const auto& v = find(m, name);
    if (v.size() != 1) throw CheckpointError(fmt::format("checkpoint {}: '{}' is not one value", path_, name), false);
    return v[0];
  }
  const std::string& path_;
  const std::map<std::string, std::vector<double>, std::less<>>& reals_;
  const std::map<std::string, std::vector<std::uint64_t>, std::less<>>& counts_;
};

}  // namespace

void Checkpoint::restore(const StateVisit& visit) const {
  Restorer r(path_, reals_, counts_);
  visit(r);
}

void remove_temporary_files(const std::string& dir) {
  std::error_code ec;
  for (const char* sub : {"checkpoints", "snapshots"}) {
    for (const auto& e : fs::directory_iterator(fs::path(dir) / sub, ec)) {
      if (e.path().extension() == ".tmp") fs::remove(e.path(), ec);
    }
  }
}

std::vector<std::string> list_checkpoints(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "checkpoints", ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path().string());
  }
  std::sort(out.rbegin(), out.rend());  // the step has a fixed width: by name is by step
  return out;
}

Checkpoint newest_valid_checkpoint(const std::string& dir, const std::function<void(const std::string&)>& warn,
                                   BuildCheck builds) {
  const std::vector<std::string> all = list_checkpoints(dir);
  if (all.empty()) throw CheckpointError(fmt::format("{}: no checkpoint in {}/checkpoints", dir, dir), false);
  for (const std::string& path : all) {
    try {
      return Checkpoint::read(path, builds);
    } catch (const CheckpointError& e) {
      if (e.incompatible) throw;
      // Set aside, not deleted (it may tell what went wrong), and out of the way of the newest `keep`.
      std::error_code ec;
      fs::rename(path, path + ".damaged", ec);
      warn(fmt::format("skipping damaged {} (renamed to {}.damaged)", e.what(), fs::path(path).filename().string()));
    }
  }
  throw CheckpointError(fmt::format("{}: none of its {} checkpoints is valid", dir, all.size()), false);
}

}  // namespace wavesph
