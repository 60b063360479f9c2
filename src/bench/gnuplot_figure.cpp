#include "bench/gnuplot_figure.hpp"

#include <cstdio>

#include "core/atomic_file.hpp"
#include "core/child_process.hpp"

namespace mg::bench {

bool run_gnuplot_figure(const std::filesystem::path& dir, const std::string& stem,
                        const std::function<std::string(const std::string& png)>& script) {
  const std::filesystem::path png = dir / (stem + ".png");
  write_file_atomically(dir / (stem + ".gp"), script(png.string()));
  TemporaryFile tmp(png);  // removed by its destructor unless committed
  tmp.close();             // gnuplot opens it by name
  ChildCommand gnuplot;
  gnuplot.argv = {"gnuplot"};
  gnuplot.input = script(tmp.path().string());  // the saved script, drawing into the temporary file
  gnuplot.out = ChildStream::inherit();
  gnuplot.err = ChildStream::discard();
  if (run_child(gnuplot).status != 0) {
    std::fprintf(stderr, "magrains: gnuplot failed or is missing: %s.png not drawn (install gnuplot-nox)\n", stem.c_str());
    return false;
  }
  tmp.commit();
  return true;
}

}  // namespace mg::bench
