#pragma once
// Figure 3 of the paper and a cluster-size figure, as gnuplot data + script text (pure
// functions of the tables; gnuplot.hpp runs them).
//
// Figure 3: one panel per phi_1/phi_2 (a, b, c for 0.053, 0.333, 1), <k_1> against
// mu_1/mu_2, one curve per mixture (and per extra-axis value) with a shaded band of
// +-1 sd over seeds or +-1 standard error of the mean.

#include <string>

#include "sweep/csv_table.hpp"

namespace mg::sweep {

enum class Band { Sd, Se };

struct GnuplotFigure {
  std::string data;    // the plotted numbers, blocks separated by two blank lines
  std::string script;  // gnuplot script reading `data_name` and writing `png_name`
};

// From aggregate.csv. Throws InputError when a column is missing or no row is usable.
GnuplotFigure figure3(const CsvTable& aggregate, Band band, const std::string& data_name,
                      const std::string& png_name);

// From cluster_sizes.csv: rows phi_1/phi_2, columns mixtures; fraction of grains in
// clusters of size s against s, one curve per mu_1/mu_2 (and extra-axis value).
GnuplotFigure cluster_size_figure(const CsvTable& sizes, const std::string& data_name, const std::string& png_name);

}  // namespace mg::sweep
