#include "bench/stats.hpp"

#include <cmath>
#include <utility>

#include "sweep/statistics.hpp"

namespace mg::stats {

// The sweep's sample statistics, with 0 instead of NaN below two samples (one: sd and se; none: all).
Summary summarize(const std::vector<double>& x) {
  const sweep::SampleStats st = sweep::sample_stats(x);
  Summary s;
  s.n = st.n;
  if (s.n == 0) return s;
  s.mean = st.mean;
  if (s.n > 1) s.sd = st.sd, s.se = st.se;
  return s;
}

double median(std::vector<double> x) { return x.empty() ? 0 : sweep::median(std::move(x)); }

namespace {
// Continued fraction for the incomplete beta function (modified Lentz).
double beta_cf(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  d = 1 / (std::abs(d) < tiny ? tiny : d);
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + aa * d, c = 1 + aa / c;
    d = 1 / (std::abs(d) < tiny ? tiny : d), c = std::abs(c) < tiny ? tiny : c;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + aa * d, c = 1 + aa / c;
    d = 1 / (std::abs(d) < tiny ? tiny : d), c = std::abs(c) < tiny ? tiny : c;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-14) break;
  }
  return h;
}
}  // namespace

double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * beta_cf(a, b, x) / a;
  return 1 - front * beta_cf(b, a, 1 - x) / b;
}

WelchTest welch(const std::vector<double>& a, const std::vector<double>& b) {
  WelchTest w;
  const Summary sa = summarize(a), sb = summarize(b);
  w.difference = sa.mean - sb.mean;
  const double va = sa.n > 0 ? sa.sd * sa.sd / sa.n : 0, vb = sb.n > 0 ? sb.sd * sb.sd / sb.n : 0;
  w.se = std::sqrt(va + vb);
  if (w.se == 0 || sa.n < 2 || sb.n < 2) {
    w.p_two_sided = w.difference == 0 ? 1.0 : 0.0;
    return w;
  }
  w.t = w.difference / w.se;
  w.dof = (va + vb) * (va + vb) / (va * va / (sa.n - 1) + vb * vb / (sb.n - 1));
  w.p_two_sided = incomplete_beta(w.dof / 2, 0.5, w.dof / (w.dof + w.t * w.t));
  return w;
}

}  // namespace mg::stats
