#include "core/particles.hpp"

#include <limits>
#include <type_traits>

namespace wavesph {

void Particles::resize(std::size_t n) {
  for_each_field([n](std::string_view, auto& f, unsigned) { f.resize(n); });
}

namespace {
template <class T>
void permute_one(std::vector<T>& f, std::vector<T>& buf, std::span<const std::uint32_t> perm) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(perm.size());
  buf.resize(perm.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) buf[i] = f[perm[i]];
  f.swap(buf);
}
}  // namespace

void Particles::permute(std::span<const std::uint32_t> perm) {
  for_each_field([&](std::string_view, auto& f, unsigned) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    if constexpr (std::is_same_v<T, double>) {
      permute_one(f, buf_d_, perm);
    } else if constexpr (std::is_same_v<T, std::uint32_t>) {
      permute_one(f, buf_u32_, perm);
    } else if constexpr (std::is_same_v<T, Kind>) {
      permute_one(f, buf_kind_, perm);
    } else {
      static_assert(std::is_same_v<T, std::uint8_t>, "add a permute buffer for this field type");
      permute_one(f, buf_u8_, perm);
    }
  });
}

std::size_t Particles::bytes_per_particle() {
  std::size_t bytes =
      sizeof(double) + sizeof(std::uint32_t) + sizeof(Kind) + sizeof(std::uint8_t);  // the permute buffers
  Particles().for_each_field([&](std::string_view, const auto& f, unsigned) {
    bytes += sizeof(typename std::decay_t<decltype(f)>::value_type);
  });
  return bytes;
}

std::size_t Particles::push(Kind k, double x_, double z_, double mass, double density) {
  const std::size_t i = size();
  resize(i + 1);
  id[i] = static_cast<std::uint32_t>(i);
  kind[i] = k;
  x[i] = x_n[i] = x_;
  z[i] = z_n[i] = z_;
  x_list[i] = z_list[i] = std::numeric_limits<double>::quiet_NaN();  // not in a list yet
  m[i] = mass;
  rho[i] = rho_n[i] = density;
  return i;
}

}  // namespace wavesph
