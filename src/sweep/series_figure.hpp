#pragma once
// The time series of a run (series.csv, run/time_series.hpp) as a gnuplot figure: four
// panels against t: <k_1> and <k>; clusters of two or more and monomers; the largest
// cluster; the kinetic energy (log scale). And the series of a sweep's points over their
// seeds. Pure text, like figures.hpp.

#include <string>

#include "sweep/csv_table.hpp"
#include "sweep/figures.hpp"

namespace mg::sweep {

// `title` heads the figure (e.g. the run folder). InputError when a column is missing or
// there is no row.
GnuplotFigure series_figure(const CsvTable& series, const std::string& title, PlotFormat format,
                            const std::string& data_name, const std::string& out_name,
                            double width_cm = kPageWidth_cm);

// True when `t` has the columns of a series.csv (its first is t_s).
bool is_series_table(const CsvTable& t);

// From a sweep's series_aggregate.csv (series_aggregate.hpp): four panels against t (<k_1>,
// clusters of two or more, the largest cluster, the kinetic energy on a log scale), one
// curve per point, the mean over its seeds with the spread of `options` (a shaded band or
// bars of +-1 sd or +-1 standard error; on the log scale a band edge at or below 0 is left
// out). Styles by mixture as in Figure 3 (plot_style.hpp). InputError when a column is
// missing or there is no row.
GnuplotFigure series_aggregate_figure(const CsvTable& aggregate, const Figure3Options& options,
                                      const std::string& data_name, const std::string& out_name);

// True when `t` has the columns of a series_aggregate.csv (a point and a t_s column).
bool is_series_aggregate_table(const CsvTable& t);

}  // namespace mg::sweep
