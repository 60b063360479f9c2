#include "physics/magnetic.hpp"

#include <algorithm>
#include <cmath>

#include "physics/dipole_force.hpp"

namespace mg::physics {
namespace {

// Every pair once, Newton's third law applied. With a cutoff, pairs beyond it contribute 0.
// Compiled with reassociation allowed (CMakeLists.txt) so the sums vectorise; the order of
// operations is fixed by the build, so a build stays bit-for-bit deterministic. No AVX-512
// clone on purpose: it sums in another order (16 lanes), so the golden scenes would then
// hold only on AVX-512 machines (what it would gain is measured in docs/speed-vs-error.md,
// "The speed-up").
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
  // Scratch kept from call to call (per thread): no allocation per step.
  thread_local std::vector<T> x, y, m, fx, fy;
  x.assign(xd.begin(), xd.end()), y.assign(yd.begin(), yd.end()), m.assign(mud.begin(), mud.end());
  fx.assign(n, T(0)), fy.assign(n, T(0));
  const T rc2 = opt.cutoff_d > 0 ? static_cast<T>(opt.cutoff_d * opt.cutoff_d) : T(INFINITY);
  all_pairs_kernel<T>(n, x.data(), y.data(), m.data(), static_cast<T>(opt.k_N), rc2, fx.data(), fy.data());
  fxd.assign(fx.begin(), fx.end());
  fyd.assign(fy.begin(), fy.end());
}

// The force on grain i from the grains [lo, hi) of a contiguous block, those within the
// cutoff; contiguous, so the loop vectorises like the all-pairs one.
template <class T>
__attribute__((target_clones("avx2", "default"))) void range_kernel(
    std::size_t lo, std::size_t hi, const T* __restrict x, const T* __restrict y, const T* __restrict m, T xi,
    T yi, T kmi, T rc2, T& fxi, T& fyi) {
  T gx = 0, gy = 0;
  for (std::size_t j = lo; j < hi; ++j) {
    const T dx = xi - x[j], dy = yi - y[j];
    const T kmm = (dx * dx + dy * dy <= rc2) ? kmi * m[j] : T(0);
    add_dipole_force(dx, dy, kmm, gx, gy);
  }
  fxi += gx;
  fyi += gy;
}

// Pairs within the cutoff found through square cells of side cutoff. The grains are sorted
// by cell (column-major, stable), so the three cells of a neighbouring column are one
// contiguous range; each grain sums its own neighbours (no third law: no write conflicts
// and a fixed order).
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
  const std::size_t cells = static_cast<std::size_t>(nx) * ny;
  std::vector<int> cx(n), cy(n);
  std::vector<std::size_t> start(cells + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    cx[i] = static_cast<int>((x[i] - *xmin) / rc);
    cy[i] = static_cast<int>((y[i] - *ymin) / rc);
    ++start[static_cast<std::size_t>(cx[i]) * ny + cy[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[static_cast<std::size_t>(cx[i]) * ny + cy[i]]++] = i;
  }
  std::vector<T> sx(n), sy(n), sm(n);
  for (std::size_t s = 0; s < n; ++s) {
    sx[s] = static_cast<T>(x[order[s]]), sy[s] = static_cast<T>(y[order[s]]), sm[s] = static_cast<T>(m[order[s]]);
  }
  // Per cell: its 3 x 3 neighbourhood gathered once into one contiguous block, then each of
  // the cell's grains summed over the block (the grain itself left out).
  const T k = static_cast<T>(opt.k_N), rc2 = static_cast<T>(rc * rc);
  std::vector<T> bx, by, bm;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b) {
      const std::size_t c = static_cast<std::size_t>(a) * ny + b;
      if (start[c] == start[c + 1]) continue;
      bx.clear(), by.clear(), bm.clear();
      std::size_t own = 0;  // where the cell's own grains begin in the block
      const int b0 = std::max(b - 1, 0), b1 = std::min(b + 1, ny - 1);
      for (int a2 = std::max(a - 1, 0); a2 <= std::min(a + 1, nx - 1); ++a2) {
        const std::size_t lo = start[static_cast<std::size_t>(a2) * ny + b0];
        const std::size_t hi = start[static_cast<std::size_t>(a2) * ny + b1 + 1];
        if (a2 == a) own = bx.size() + (start[c] - lo);
        bx.insert(bx.end(), sx.begin() + lo, sx.begin() + hi);
        by.insert(by.end(), sy.begin() + lo, sy.begin() + hi);
        bm.insert(bm.end(), sm.begin() + lo, sm.begin() + hi);
      }
      for (std::size_t s = start[c]; s < start[c + 1]; ++s) {
        const std::size_t self = own + (s - start[c]);
        const T xi = sx[s], yi = sy[s], kmi = k * sm[s];
        T fxi = 0, fyi = 0;
        range_kernel<T>(0, self, bx.data(), by.data(), bm.data(), xi, yi, kmi, rc2, fxi, fyi);
        range_kernel<T>(self + 1, bx.size(), bx.data(), by.data(), bm.data(), xi, yi, kmi, rc2, fxi, fyi);
        fx[order[s]] = fxi;
        fy[order[s]] = fyi;
      }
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
