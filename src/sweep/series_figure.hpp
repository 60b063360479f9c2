#pragma once
// The time series of a run (series.csv, run/time_series.hpp) as a gnuplot figure: four
// panels against t: <k_1> and <k>; clusters of two or more and monomers; the largest
// cluster; the kinetic energy (log scale). And the series of a sweep's points over their
// seeds. Pure text, like figures.hpp.

#include <string>

#include "scene/config.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/figures.hpp"

namespace mg::sweep {

// The unit of kinetic energy of the progress line and the stop rule (stop.ke_threshold_fwd),
// F_w d = m g d, in joules, for a scene's g.
double fw_d_J(const SceneConfig& config);

// `title` heads the figure (e.g. the run folder). The kinetic energy is drawn in F_w d when
// `fw_d_joules` > 0 (the run's fw_d_J), else in J. InputError when a column is missing or
// there is no row.
GnuplotFigure series_figure(const CsvTable& series, const std::string& title, PlotFormat format,
                            const std::string& data_name, const std::string& out_name,
                            double width_cm = kPageWidth_cm, double fw_d_joules = 0);

// True when `t` has the columns of a series.csv (its first is t_s).
bool is_series_table(const CsvTable& t);

// From a sweep's series_aggregate.csv (series_aggregate.hpp): four panels against t (<k_1>,
// clusters of two or more, the largest cluster, the kinetic energy on a log scale), one
// curve per point, the mean over its seeds with the spread of `options` (a shaded band or
// bars of +-1 sd or +-1 standard error; on the log scale a band edge at or below 0 is left
// out). The kinetic energy in F_w d (its kinetic_energy_fwd columns), or in J from a table
// written before they were. Styles by mixture as in Figure 3 (plot_style.hpp). InputError when a column is
// missing or there is no row.
GnuplotFigure series_aggregate_figure(const CsvTable& aggregate, const Figure3Options& options,
                                      const std::string& data_name, const std::string& out_name);

// True when `t` has the columns of a series_aggregate.csv (a point and a t_s column).
bool is_series_aggregate_table(const CsvTable& t);

}  // namespace mg::sweep
