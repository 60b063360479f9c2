#pragma once
// A panel grid: a scene key on the rows, one on the columns and optionally one on pages, each
// with its values, fixed overrides, the seed shown (one, or the representative one), where runs
// are found and kept, and how cells are drawn. From a grid file (docs/rendering.md, "Panels")
// or from a sweep file and its output folder (`magrains panel --from-sweep`).
//
//   title = "μ₁/μ₂ = 1"                                   # default: the fixed keys' labels
//   rows = { key = "scene.mixture", values = ["DD", "TT", "DT", "TD"] }
//   columns = { key = "scene.mix_ratio", values = [0.053, 0.333, 1.0] }
//   pages = { key = "scene.dipole_ratio", values = [1, 5] }   # optional: one file per value
//   fix = { "scene.dipole_ratio" = 1, "propulsion.period_steps" = 5 }
//   seed = 1                                              # or "representative" (with seeds)

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/config.hpp"
#include "sweep/sweep_points.hpp"
#include "sweep/sweep_spec.hpp"

namespace mg::panel {

struct GridAxis {
  std::string role;                      // "rows", "columns", "pages"
  std::string key;                       // a scene key, "propulsion.period_steps"
  std::vector<sweep::AxisValue> values;  // TOML text and label of each value
  std::string origin;                    // "grid.toml:4" (or the sweep file's line) for messages
};

struct CellStyle {
  std::string color = "type";
  bool contacts = false;
  bool headings = true;     // heading marks on the grains
  bool figures = true;      // cell captions: <k_1>, clusters of 2+, seed (false: the time)
  double font_scale = 1.0;  // every text size, 0.5..4
  int cell_px = 440;        // side of a square cell (PDF/SVG: points at 72 dpi)
  double dpi = 0;           // PNG pHYs and the PDF/SVG page size; 0: none (PDF 1 px = 1 pt)
  // The printed width (core/print_width.hpp) in cm; 0: none (the cells are cell_px). With a
  // width the cells follow from it, at dpi (300 when 0). Where it was given, for messages
  // "<origin>: <what is wrong><got>": "grid.toml:12: width" and ` (got "page")`, or "--width page".
  double width_cm = 0;
  std::string width_origin, width_got;
};

struct GridSpec {
  std::string source;                   // the grid or sweep file, for messages
  std::string base_text, base_source;   // the base scene's TOML and its name ("default")
  std::vector<Override> fixed;          // "key=value" for every cell, with their lines
  std::string title;                    // empty: the labels of the fixed axis-like keys
  GridAxis rows, columns;
  std::optional<GridAxis> pages;
  std::optional<std::uint64_t> seed;    // the seed shown; nullopt: the representative seed
  std::vector<std::uint64_t> seeds;     // representative: the seeds whose median <k_1> is taken
  std::filesystem::path runs_dir;       // run folders of cells simulated now
  std::vector<std::filesystem::path> reuse;  // roots searched for finished run folders
  std::filesystem::path out;            // the picture (pages: <stem>-<value><ext>)
  CellStyle style;
  // --from-sweep: the sweep's points; a cell that is one of them runs as that point, into
  // sweep_out (with point.json and config.hash), so the sweep finds it done.
  std::vector<sweep::SweepPoint> sweep_points;
  std::filesystem::path sweep_out;
};

// Reads a grid file. InputError "<file>:<line>: <key>: <what>" for an unknown key, an empty
// axis, a key on two axes, a value of a wrong kind for the file (values of a wrong type for
// their scene key are found by expand_grid, before anything runs).
GridSpec parse_grid_file(const std::filesystem::path& path);

struct FromSweep {
  std::string sweep_file;
  std::string rows, columns, pages;  // scene keys ("mixture" means "scene.mixture"); pages optional
  std::vector<std::string> fixes;    // "KEY=VALUE" (--fix)
  std::optional<std::uint64_t> seed; // nullopt: representative
  std::filesystem::path sweep_out;   // the sweep's --out folder
};
// A grid over a sweep's own axes and values: every axis of more than one value must be on the
// rows, columns or pages or be fixed. InputError naming the flag or the sweep file's line.
GridSpec grid_from_sweep(const FromSweep& f);

}  // namespace mg::panel
