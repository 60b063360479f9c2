#pragma once
// The time series of a run (series.csv, run/time_series.hpp) as a gnuplot figure: four
// panels against t: <k_1> and <k>; clusters of two or more and monomers; the largest
// cluster; the kinetic energy (log scale). Pure text, like figures.hpp.

#include <string>

#include "sweep/csv_table.hpp"
#include "sweep/figures.hpp"

namespace mg::sweep {

// `title` heads the figure (e.g. the run folder). InputError when a column is missing or
// there is no row.
GnuplotFigure series_figure(const CsvTable& series, const std::string& title, PlotFormat format,
                            const std::string& data_name, const std::string& out_name);

// True when `t` has the columns of a series.csv (its first is t_s).
bool is_series_table(const CsvTable& t);

}  // namespace mg::sweep
