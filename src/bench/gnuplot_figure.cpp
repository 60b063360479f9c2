#include "bench/gnuplot_figure.hpp"

#include <cstdio>
#include <cstdlib>

namespace mg::bench {

bool run_gnuplot_figure(const std::filesystem::path& dir, const std::string& stem) {
  const std::string cmd = "gnuplot '" + (dir / (stem + ".gp")).string() + "' 2>/dev/null";
  const std::filesystem::path tmp = dir / ("." + stem + ".png.tmp");
  std::error_code ec;
  if (std::system(cmd.c_str()) != 0) {
    std::filesystem::remove(tmp, ec);
    std::fprintf(stderr, "magrains: gnuplot failed or is missing: %s.png not drawn (install gnuplot-nox)\n", stem.c_str());
    return false;
  }
  std::filesystem::rename(tmp, dir / (stem + ".png"), ec);
  return !ec;
}

}  // namespace mg::bench
