#include "physics/magnetic.hpp"

#include <algorithm>
#include <cmath>

#include "physics/dipole_force.hpp"

namespace mg::physics {
namespace {

// Every pair once, Newton's third law applied. With a cutoff, pairs beyond it contribute 0.
// Compiled with reassociation allowed (CMakeLists.txt) so the sums vectorise; the order of
// operations is fixed by the build, so a build stays bit-for-bit deterministic.
template <class T>
__attribute__((target_clones("avx2", "default"))) void all_pairs_kernel(
    std::size_t n, const T* __restrict x, const T* __restrict y, const T* __restrict m, T k, T rc2,
    T* __restrict fx, T* __restrict fy) {
  for (std::size_t i = 0; i < n; ++i) {
    const T xi = x[i], yi = y[i], kmi = k * m[i];
    T fxi = 0, fyi = 0;
    for (std::size_t j = i + 1; j < n; ++j) {
      const T dx = xi - x[j], dy = yi - y[j];
      const T kmm = (dx * dx + dy * dy <= rc2) ? kmi * m[j] : T(0);
      T gx = 0, gy = 0;
      add_dipole_force(dx, dy, kmm, gx, gy);
      fxi += gx;
      fyi += gy;
      fx[j] -= gx;
      fy[j] -= gy;
    }
    fx[i] += fxi;
    fy[i] += fyi;
  }
}

template <class T>
void all_pairs(const MagneticOptions& opt, const std::vector<double>& xd, const std::vector<double>& yd,
               const std::vector<double>& mud, std::vector<double>& fxd, std::vector<double>& fyd) {
  const std::size_t n = xd.size();
  std::vector<T> x(xd.begin(), xd.end()), y(yd.begin(), yd.end()), m(mud.begin(), mud.end());
  std::vector<T> fx(n, T(0)), fy(n, T(0));
  const T rc2 = opt.cutoff_d > 0 ? static_cast<T>(opt.cutoff_d * opt.cutoff_d) : T(INFINITY);
  all_pairs_kernel<T>(n, x.data(), y.data(), m.data(), static_cast<T>(opt.k_N), rc2, fx.data(), fy.data());
  fxd.assign(fx.begin(), fx.end());
  fyd.assign(fy.begin(), fy.end());
}

// Pairs within the cutoff found through square cells of side cutoff; each grain sums its
// own neighbours (no third law, so no write conflicts and a fixed order).
template <class T>
void cell_list(const MagneticOptions& opt, const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& m, std::vector<double>& fx, std::vector<double>& fy) {
  const std::size_t n = x.size();
  fx.assign(n, 0.0);
  fy.assign(n, 0.0);
  if (n == 0) return;
  const double rc = opt.cutoff_d;
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
  const int nx = static_cast<int>((*xmax - *xmin) / rc) + 1, ny = static_cast<int>((*ymax - *ymin) / rc) + 1;
  std::vector<int> head(static_cast<std::size_t>(nx) * ny, -1), next(n, -1), cx(n), cy(n);
  for (std::size_t i = n; i-- > 0;) {
    cx[i] = static_cast<int>((x[i] - *xmin) / rc);
    cy[i] = static_cast<int>((y[i] - *ymin) / rc);
    auto& h = head[static_cast<std::size_t>(cx[i]) * ny + cy[i]];
    next[i] = h;
    h = static_cast<int>(i);
  }
  const T k = static_cast<T>(opt.k_N), rc2 = static_cast<T>(rc * rc);
  for (std::size_t i = 0; i < n; ++i) {
    T fxi = 0, fyi = 0;
    const T xi = static_cast<T>(x[i]), yi = static_cast<T>(y[i]), kmi = k * static_cast<T>(m[i]);
    for (int a = std::max(cx[i] - 1, 0); a <= std::min(cx[i] + 1, nx - 1); ++a)
      for (int b = std::max(cy[i] - 1, 0); b <= std::min(cy[i] + 1, ny - 1); ++b)
        for (int j = head[static_cast<std::size_t>(a) * ny + b]; j >= 0; j = next[j]) {
          if (static_cast<std::size_t>(j) == i) continue;
          const T dx = xi - static_cast<T>(x[j]), dy = yi - static_cast<T>(y[j]);
          if (dx * dx + dy * dy > rc2) continue;
          add_dipole_force(dx, dy, kmi * static_cast<T>(m[j]), fxi, fyi);
        }
    fx[i] = fxi;
    fy[i] = fyi;
  }
}

}  // namespace

void magnetic_forces(const MagneticOptions& opt, const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& mu, std::vector<double>& fx, std::vector<double>& fy) {
  const bool use_cells = opt.cell_list && opt.cutoff_d > 0;
  const bool single = opt.precision == ForcePrecision::Float;
  if (use_cells)
    single ? cell_list<float>(opt, x, y, mu, fx, fy) : cell_list<double>(opt, x, y, mu, fx, fy);
  else
    single ? all_pairs<float>(opt, x, y, mu, fx, fy) : all_pairs<double>(opt, x, y, mu, fx, fy);
}

}  // namespace mg::physics
