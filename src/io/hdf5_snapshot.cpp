#include "io/hdf5_snapshot.hpp"

#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <type_traits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"

namespace wavesph {

namespace {

using hdf5::Handle;
using hdf5::native_type;

template <class T>
std::string xdmf_type() {
  if constexpr (std::is_enum_v<T>) return xdmf_type<std::underlying_type_t<T>>();
  if constexpr (std::is_same_v<T, double>) return "NumberType=\"Float\" Precision=\"8\"";
  if constexpr (std::is_same_v<T, std::uint32_t>) return "NumberType=\"UInt\" Precision=\"4\"";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "NumberType=\"UChar\" Precision=\"1\"";
}

void write_scalar_attr(const hdf5::MemoryFile& file, const char* name, hid_t type, const void* v) {
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate2(file.id(), name, type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  file.check(attr.id >= 0 && H5Awrite(attr.id, type, v) >= 0, "attribute");
}

}  // namespace

void write_snapshot(const std::string& path, const Particles& s, double time, std::uint64_t step) {
  hdf5::MemoryFile file(path, "snapshot");
  Handle dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  H5Pset_obj_track_times(dcpl.id, 0);  // no timestamps: the same state gives the same bytes
  const hsize_t n = s.size();
  Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  s.for_each_field([&](std::string_view name, const auto& f, unsigned flags) {
    if (!(flags & kOutput)) return;
    using T = typename std::decay_t<decltype(f)>::value_type;
    const std::string nm(name);
    Handle ds{H5Dcreate2(file.id(), nm.c_str(), native_type<T>(), space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT),
              H5Dclose};
    file.check(ds.id >= 0, "dataset create");
    if (n > 0)
      file.check(H5Dwrite(ds.id, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, f.data()) >= 0, "dataset write");
  });
  write_scalar_attr(file, "time", H5T_NATIVE_DOUBLE, &time);
  write_scalar_attr(file, "step", H5T_NATIVE_UINT64, &step);
  file.commit(false);  // a snapshot is not fsynced: the checkpoint is the way back
}

std::vector<double> read_snapshot_field(const std::string& path, const std::string& name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw OutputError(fmt::format("cannot open snapshot {}", path));
  Handle ds{H5Dopen2(file.id, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw OutputError(fmt::format("snapshot {} has no dataset '{}'", path, name));
  Handle space{H5Dget_space(ds.id), H5Sclose};
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.id, &n, nullptr);
  std::vector<double> v(n);
  if (n > 0 && H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    throw OutputError(fmt::format("cannot read '{}' from {}", name, path));
  }
  return v;
}

double read_snapshot_time(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw OutputError(fmt::format("cannot open snapshot {}", path));
  Handle attr{H5Aopen(file.id, "time", H5P_DEFAULT), H5Aclose};
  double t = 0;
  if (attr.id < 0 || H5Aread(attr.id, H5T_NATIVE_DOUBLE, &t) < 0) {
    throw OutputError(fmt::format("snapshot {} has no time", path));
  }
  return t;
}

void XdmfIndex::add(const std::string& file, double time, std::size_t n, const Particles& s) {
  entries_.push_back({file, time, n});
  write(s);
}

void XdmfIndex::assign(std::vector<Entry> entries, const Particles& s) {
  entries_ = std::move(entries);
  write(s);
}

void XdmfIndex::write(const Particles& s) {
  if (fields_.empty()) {
    s.for_each_field([&](std::string_view name, const auto& f, unsigned flags) {
      using T = typename std::decay_t<decltype(f)>::value_type;
      if (flags & kOutput) fields_.emplace_back(std::string(name), xdmf_type<T>());
    });
  }
  std::string x =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& e : entries_) {
    x += fmt::format(
        "   <Grid Name=\"t={:.6f}\" GridType=\"Uniform\">\n    <Time Value=\"{:.17g}\"/>\n"
        "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n"
        "    <Geometry GeometryType=\"X_Y\">\n",
        e.time, e.time, e.n);
    for (const char* c : {"x", "z"}) {
      x += fmt::format(
          "     <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
          "{}:/{}</DataItem>\n",
          e.n, e.file, c);
    }
    x += "    </Geometry>\n";
    for (const auto& [name, type] : fields_) {
      x += fmt::format(
          "    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">\n"
          "     <DataItem Dimensions=\"{}\" {} Format=\"HDF\">{}:/{}</DataItem>\n"
          "    </Attribute>\n",
          name, e.n, type, e.file, name);
    }
    x += "   </Grid>\n";
  }
  x += "  </Grid>\n </Domain>\n</Xdmf>\n";
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp);
    out << x;
    if (!out.flush()) throw OutputError(fmt::format("cannot write {}", tmp));
  }
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) throw OutputError(fmt::format("cannot write {}", path_));
}

}  // namespace wavesph
