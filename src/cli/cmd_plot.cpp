// magrains plot RUN_DIR/series.csv [--out FILE.png|.pdf|.svg]: a run over time.
// magrains plot SWEEP/series_aggregate.csv [--out FILE.png|.pdf|.svg] [--band sd|se] [--spread band|bars|none]:
//               sweep points over time, mean over seeds.
// magrains plot AGGREGATE.csv [--out FILE.png|.pdf|.svg] [--band sd|se] [--spread band|bars|none]
//               [--clusters FILE.png|.pdf|.svg] [--sizes CLUSTER_SIZES.csv] [--heading TEXT] [--ymax Y]
//               [--width column|page|LENGTH]
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "sweep/csv_table.hpp"
#include "sweep/figures.hpp"
#include "sweep/gnuplot.hpp"
#include "sweep/series_figure.hpp"

namespace mg::cli {

void add_plot_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("plot",
                                 "Figure 3 of the paper (and a cluster-size figure) from a sweep's aggregate.csv; "
                                 "a run's series.csv or a sweep's series_aggregate.csv against time");
  struct Args {
    std::string aggregate, out = "fig3.png", band = "se", spread = "band", clusters, heading;
    double ymax = 0;
    bool no_clusters = false;
    std::string style_sheet, sizes, width = "page";
    bool out_given = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("aggregate", a->aggregate,
                  "aggregate.csv or series_aggregate.csv written by `magrains sweep` or `collect`, or a run's "
                  "series.csv");
  cmd->add_option("--out", a->out,
                  "Figure 3 as .png, .pdf or .svg (its .dat and its script, e.g. fig3.png.gp, beside it); for a series.csv default "
                  "series.png beside it, for a series_aggregate.csv series-aggregate.png beside it")
      ->capture_default_str()
      ->check(non_empty_path())
      ->each([a](const std::string&) { a->out_given = true; });
  cmd->add_option("--band", a->band,
                  "Shaded band: se (standard error of the mean, the paper's \"standard deviation of the mean\") "
                  "or sd (over seeds)")
      ->check(CLI::IsMember({"sd", "se"}))
      ->capture_default_str();
  cmd->add_option("--spread", a->spread, "The spread drawn: band (shaded), bars (error bars) or none")
      ->check(CLI::IsMember({"band", "bars", "none"}))
      ->capture_default_str();
  cmd->add_option("--clusters", a->clusters,
                  "Cluster-size figure (.png, .pdf, .svg), from cluster_sizes.csv beside AGGREGATE "
                  "(default: cluster-sizes beside --out, in its format)");
  cmd->add_flag("--no-clusters", a->no_clusters, "Skip the cluster-size figure");
  cmd->add_option("--sizes", a->sizes,
                  "The cluster-size table to draw (default: cluster_sizes.csv beside AGGREGATE)")
      ->check(non_empty_path());
  cmd->add_option("--width", a->width,
                  "Printed width: column (8.5 cm), page (17.5 cm) or a length such as 12cm or 3.35in; text is "
                  "at least 7 pt at that width, PDF and SVG carry it, PNG is it at 300 dpi")
      ->capture_default_str();
  cmd->add_option("--style-sheet", a->style_sheet,
                  "Draw the style sheet instead (.png, .pdf, .svg): every mark of the plots (docs/figures.md)")
      ->check(non_empty_path());
  cmd->add_option("--heading", a->heading,
                  "Words put before the headings of Figure 3 and the cluster-size figure, to name the model "
                  "or sweep (\"the authors' model: <k_1> against ...\"); one line")
      ->check(one_line_text());
  cmd->add_option("--ymax", a->ymax,
                  "Top of every panel's <k_1> axis of Figure 3 (default: each panel its own, from its data); "
                  "the same for two figures compared by eye")
      ->check(finite_range(0.5, 100));
  cmd->callback([a, &exit_code] {
    namespace fs = std::filesystem;
    const double width_cm = sweep::parse_print_width_cm(a->width);
    if (!a->style_sheet.empty()) {
      if (!a->aggregate.empty()) throw InputError("--style-sheet: draws the style sheet alone; give no " + a->aggregate);
      const sweep::PlotFormat format = sweep::plot_format(a->style_sheet, "--style-sheet");
      sweep::render_with_gnuplot(a->style_sheet, format, [&](const std::string& data, const std::string& name) {
        return sweep::style_sheet_figure(format, data, name, width_cm);
      });
      std::fprintf(stderr, "magrains: wrote %s\n", a->style_sheet.c_str());
      exit_code = 0;
      return;
    }
    if (a->aggregate.empty()) throw InputError("plot: give an aggregate.csv, series_aggregate.csv or series.csv");
    sweep::Figure3Options options;
    options.format = sweep::plot_format(a->out);
    options.width_cm = width_cm;
    const sweep::CsvTable table = sweep::load_csv(a->aggregate);
    if (sweep::is_series_table(table)) {  // a run's series.csv: the time-series figure
      const fs::path out = a->out_given ? fs::path(a->out)
                                        : fs::path(a->aggregate).parent_path() / "series.png";
      const sweep::PlotFormat format = sweep::plot_format(out.string());
      const std::string title = fs::path(a->aggregate).parent_path().filename().string() + ": measured over time";
      // The kinetic energy in F_w d, with the g of the run's config.toml beside the series
      // (in J when there is none).
      const fs::path config = fs::path(a->aggregate).parent_path() / "config.toml";
      const double fw_d = fs::is_regular_file(config) ? sweep::fw_d_J(load_config_file(config.string())) : 0.0;
      sweep::render_with_gnuplot(out, format, [&](const std::string& data, const std::string& name) {
        return sweep::series_figure(table, title, format, data, name, width_cm, fw_d);
      });
      std::fprintf(stderr, "magrains: wrote %s\n", out.string().c_str());
      exit_code = 0;
      return;
    }
    options.spread = a->spread == "bars"   ? sweep::Spread::Bars
                     : a->spread == "none" ? sweep::Spread::None
                                           : sweep::Spread::Band;
    if (sweep::is_series_aggregate_table(table)) {  // a sweep's series over seeds
      const fs::path out = a->out_given ? fs::path(a->out)
                                        : fs::path(a->aggregate).parent_path() / "series-aggregate.png";
      options.format = sweep::plot_format(out.string());
      options.band = a->band == "sd" ? sweep::Band::Sd : sweep::Band::Se;
      sweep::render_with_gnuplot(out, options.format, [&](const std::string& data, const std::string& name) {
        return sweep::series_aggregate_figure(table, options, data, name);
      });
      std::fprintf(stderr, "magrains: wrote %s (band: %s)\n", out.string().c_str(),
                   options.band == sweep::Band::Sd ? "sd" : "se");
      exit_code = 0;
      return;
    }
    const sweep::PlotFormat cluster_format =
        a->clusters.empty() ? options.format : sweep::plot_format(a->clusters, "--clusters");
    const sweep::CsvTable& agg = table;
    options.band = a->band == "se" ? sweep::Band::Se : sweep::Band::Sd;
    options.heading = a->heading;
    options.ymax = a->ymax;
    sweep::render_with_gnuplot(a->out, options.format, [&](const std::string& data, const std::string& name) {
      return sweep::figure3(agg, options, data, name);
    });
    std::fprintf(stderr, "magrains: wrote %s (band: %s)\n", a->out.c_str(), a->band.c_str());
    if (!a->no_clusters) {
      const fs::path sizes =
          a->sizes.empty() ? fs::path(a->aggregate).parent_path() / "cluster_sizes.csv" : fs::path(a->sizes);
      if (!fs::exists(sizes)) {
        if (!a->clusters.empty() || !a->sizes.empty())
          throw InputError(sizes.string() + ": missing (needed for " + (a->sizes.empty() ? "--clusters" : "--sizes") + ")");
      } else {
        const fs::path png = a->clusters.empty()
                                 ? fs::path(a->out).parent_path() / ("cluster-sizes" + fs::path(a->out).extension().string())
                                 : fs::path(a->clusters);
        const sweep::CsvTable table = sweep::load_csv(sizes.string());
        sweep::render_with_gnuplot(png, cluster_format, [&](const std::string& data, const std::string& name) {
          return sweep::cluster_size_figure(table, cluster_format, data, name, a->heading, width_cm);
        });
        std::fprintf(stderr, "magrains: wrote %s\n", png.string().c_str());
      }
    }
    exit_code = 0;
  });
}

}  // namespace mg::cli
