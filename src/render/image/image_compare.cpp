#include "render/image/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mg::render {
namespace {

// Largest squared YIQ distance pixelmatch can produce (black vs white).
constexpr double kMaxYiqDelta = 35215.0;

double blend_white(double c, double a) { return 255.0 + (c - 255.0) * a; }

struct Yiq {
  double y, i, q;
};

Yiq yiq_of(const unsigned char* p) {
  const double a = p[3] / 255.0;
  const double r = blend_white(p[0], a), g = blend_white(p[1], a), b = blend_white(p[2], a);
  return {r * 0.29889531 + g * 0.58662247 + b * 0.11448223,
          r * 0.59597799 - g * 0.27417610 - b * 0.32180189,
          r * 0.21147017 - g * 0.52261711 + b * 0.31114694};
}

// Signed squared YIQ delta (pixelmatch's colorDelta): sign says which is brighter.
double color_delta(const unsigned char* a, const unsigned char* b, bool y_only = false) {
  const Yiq p = yiq_of(a), q = yiq_of(b);
  const double dy = p.y - q.y;
  if (y_only) return dy;
  const double di = p.i - q.i, dq = p.q - q.q;
  const double delta = 0.5053 * dy * dy + 0.299 * di * di + 0.1957 * dq * dq;
  return p.y > q.y ? -delta : delta;
}

bool has_many_siblings(const Image& img, int x1, int y1) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, img.width - 1), y2 = std::min(y1 + 1, img.height - 1);
  const unsigned char* c = img.pixel(x1, y1);
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  for (int x = x0; x <= x2; ++x)
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      const unsigned char* p = img.pixel(x, y);
      if (p[0] == c[0] && p[1] == c[1] && p[2] == c[2] && p[3] == c[3]) ++zeroes;
      if (zeroes > 2) return true;
    }
  return false;
}

// pixelmatch's anti-aliasing test: the pixel of `a` at (x1, y1) lies between a darkest and
// a brightest neighbour, and one of those has flat surroundings in both images.
bool antialiased(const Image& a, int x1, int y1, const Image& b) {
  const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
  const int x2 = std::min(x1 + 1, a.width - 1), y2 = std::min(y1 + 1, a.height - 1);
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  double min = 0, max = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  for (int x = x0; x <= x2; ++x)
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      const double delta = color_delta(a.pixel(x1, y1), a.pixel(x, y), true);
      if (delta == 0) {
        if (++zeroes > 2) return false;
      } else if (delta < min) {
        min = delta, min_x = x, min_y = y;
      } else if (delta > max) {
        max = delta, max_x = x, max_y = y;
      }
    }
  if (min == 0 || max == 0) return false;
  return (has_many_siblings(a, min_x, min_y) && has_many_siblings(b, min_x, min_y)) ||
         (has_many_siblings(a, max_x, max_y) && has_many_siblings(b, max_x, max_y));
}

void put(Image& img, int x, int y, unsigned char r, unsigned char g, unsigned char b) {
  unsigned char* p = img.pixel(x, y);
  p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
}

}  // namespace

double yiq_distance(const unsigned char* a, const unsigned char* b) {
  return std::sqrt(std::abs(color_delta(a, b)) / kMaxYiqDelta);
}

std::string CompareResult::summary() const {
  if (!same_size) return "the images differ in size";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%ld of %d pixels differ (%.3f%%), %ld anti-aliasing, max delta %.3f",
                differing_pixels, diff.width * diff.height, 100.0 * differing_fraction,
                antialiased_pixels, max_delta);
  return buf;
}

CompareResult compare_images(const Image& actual, const Image& expected, const CompareOptions& options) {
  CompareResult r;
  r.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!r.same_size) return r;
  r.diff = Image(expected.width, expected.height);
  const double max_delta = kMaxYiqDelta * options.threshold * options.threshold;
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const unsigned char* pa = actual.pixel(x, y);
      const unsigned char* pe = expected.pixel(x, y);
      const double delta = std::abs(color_delta(pa, pe));
      r.max_delta = std::max(r.max_delta, std::sqrt(delta / kMaxYiqDelta));
      if (delta > max_delta) {
        const bool aa = !options.include_antialiasing &&
                        (antialiased(actual, x, y, expected) || antialiased(expected, x, y, actual));
        if (aa) {
          ++r.antialiased_pixels;
          put(r.diff, x, y, 255, 210, 0);
        } else {
          ++r.differing_pixels;
          put(r.diff, x, y, 230, 0, 0);
        }
      } else {
        // The expected image's brightness, faded towards white.
        const double luma = yiq_of(pe).y;
        const auto v = static_cast<unsigned char>(std::lround(255.0 + (luma - 255.0) * 0.1));
        put(r.diff, x, y, v, v, v);
      }
    }
  r.differing_fraction =
      static_cast<double>(r.differing_pixels) / (static_cast<double>(expected.width) * expected.height);
  r.passed = r.differing_fraction <= options.max_differing_fraction;
  return r;
}

}  // namespace mg::render
