#include "physics/solver_registry.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "physics/wcsph_solver.hpp"

namespace wavesph {

namespace {

// What every solver is built from besides its policies.
struct Parts {
  Particles particles;
  const SphParams& prm;
  const CellGrid& grid;
  std::optional<Piston> piston;
};

// make(std::type_identity<T>{}) for the type T of the list whose kName is `name`.
template <class... T, class Make>
std::unique_ptr<Stepper> by_name(TypeList<T...>, std::string_view name, std::string_view what, Make&& make) {
  std::unique_ptr<Stepper> out;
  (void)((name == T::kName && (out = make(std::type_identity<T>{}), true)) || ...);
  if (!out) throw std::invalid_argument(fmt::format("unknown {} '{}'", what, name));
  return out;
}

template <class Kernel, class Viscosity, bool kXsph, bool kKgc>
std::unique_ptr<Stepper> solver(Parts& a) {
  return std::make_unique<WcsphSolver<Kernel, Viscosity, kXsph, kKgc>>(
      std::move(a.particles), a.prm, Viscosity::from(a.prm), a.grid, std::move(a.piston));
}

template <class Kernel, class Viscosity>
std::unique_ptr<Stepper> with_flags(Parts& a) {
  if (a.prm.xsph) {
    return a.prm.kernel_correction ? solver<Kernel, Viscosity, true, true>(a)
                                   : solver<Kernel, Viscosity, true, false>(a);
  }
  return a.prm.kernel_correction ? solver<Kernel, Viscosity, false, true>(a)
                                 : solver<Kernel, Viscosity, false, false>(a);
}

}  // namespace

std::unique_ptr<Stepper> make_wcsph_solver(Particles particles, const SphParams& prm, const CellGrid& grid,
                                           const std::optional<PistonParams>& piston) {
  Parts p{std::move(particles), prm, grid, std::nullopt};
  if (piston) p.piston.emplace(*piston);
  return by_name(Kernels{}, prm.kernel, "kernel", [&](auto kernel) {
    return by_name(Viscosities{}, prm.viscosity, "viscosity model", [&](auto viscosity) {
      return with_flags<typename decltype(kernel)::type, typename decltype(viscosity)::type>(p);
    });
  });
}

CellGrid wcsph_grid(double x_lo, double z_lo, double x_hi, double z_hi, double h) {
  return CellGrid::covering(x_lo, z_lo, x_hi, z_hi, (2.0 + kCellSkin) * h);
}

}  // namespace wavesph
