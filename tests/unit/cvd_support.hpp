#pragma once
// Colour-vision-deficiency simulation for the colour tests: Machado, Oliveira & Fernandes,
// "A physiologically-based model for simulation of color vision deficiency", IEEE TVCG 15
// (2009), full-severity (1.0) matrices applied in linear sRGB; greyscale as CIE Y; colour
// distances as CIE 1976 Delta E in CIELAB (D65 white).

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace mg::testing {

using Rgb = std::array<double, 3>;  // linear sRGB, or CIELAB (L*, a*, b*)
using Matrix = double[3][3];

inline const Matrix kDeuteranopia = {{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413},
                                     {-0.011820, 0.042940, 0.968881}};
inline const Matrix kProtanopia = {{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216},
                                   {-0.003882, -0.048116, 1.051998}};
inline const Matrix kTritanopia = {{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602},
                                   {0.004733, 0.691367, 0.303900}};

inline double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

inline Rgb linear_rgb(double r, double g, double b) { return {to_linear(r), to_linear(g), to_linear(b)}; }
// "#RRGGBB" to linear sRGB.
inline Rgb linear_rgb(const std::string& hex) {
  auto channel = [&](int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
  return linear_rgb(channel(0), channel(1), channel(2));
}

inline Rgb simulate(const Rgb& v, const Matrix& m) {
  Rgb out{};
  for (int i = 0; i < 3; ++i)
    out[static_cast<std::size_t>(i)] = std::clamp(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2], 0.0, 1.0);
  return out;
}

inline Rgb greyscale(const Rgb& v) {
  const double y = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
  return {y, y, y};
}

inline Rgb to_lab(const Rgb& v) {
  const double x = (0.4124 * v[0] + 0.3576 * v[1] + 0.1805 * v[2]) / 0.95047;
  const double y = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
  const double z = (0.0193 * v[0] + 0.1192 * v[1] + 0.9505 * v[2]) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

inline double delta_e(const Rgb& a, const Rgb& b) {
  const Rgb p = to_lab(a), q = to_lab(b);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

// The smallest Delta E of two colours over the three deficiencies and greyscale, and which.
struct WorstCase {
  double delta_e = 1e9;
  const char* vision = "";
};
inline WorstCase worst_case(const Rgb& a, const Rgb& b) {
  WorstCase w;
  auto consider = [&](double d, const char* vision) {
    if (d < w.delta_e) w = {d, vision};
  };
  consider(delta_e(simulate(a, kDeuteranopia), simulate(b, kDeuteranopia)), "deuteranopia");
  consider(delta_e(simulate(a, kProtanopia), simulate(b, kProtanopia)), "protanopia");
  consider(delta_e(simulate(a, kTritanopia), simulate(b, kTritanopia)), "tritanopia");
  consider(delta_e(greyscale(a), greyscale(b)), "greyscale");
  return w;
}

}  // namespace mg::testing
