// magrains gallery RUN_DIR... [--out FILE.png|.svg|.pdf] [--width column|page|LEN] [--dpi D]: representative
// clusters of saved states
// (globular, linear, branched, square and triangular arrangements, the TD triangle), picked
// by the analysis' own measures (render/page/gallery_pick.hpp) and drawn zoomed with captions.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "analysis/analysis.hpp"
#include "cli/commands.hpp"
#include "cli/flag_checks.hpp"
#include "cli/render_args.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/print_width.hpp"
#include "render/page/gallery.hpp"
#include "render/page/gallery_pick.hpp"
#include "render/image/image.hpp"
#include "render/page/picture_checks.hpp"
#include "render/page/picture_file.hpp"
#include "render/page/print_fit.hpp"

namespace mg::cli {

void add_gallery_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("gallery", "Representative clusters of saved states, zoomed and captioned (Fig. 4)");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("gallery.png");
  auto color = std::make_shared<std::string>("type");
  auto no_contacts = std::make_shared<bool>(false);
  auto no_headings = std::make_shared<bool>(false);
  auto columns = std::make_shared<int>(3);
  auto cell_px = std::make_shared<int>(380);
  auto font_scale = std::make_shared<double>(1.0);
  auto dpi = std::make_shared<double>(0.0);
  auto width = std::make_shared<std::string>();
  auto title = std::make_shared<std::string>("Cluster structures");
  cmd->add_option("RUN_DIR", *inputs, "Run folders (or .xyz states)")->required();
  cmd->add_option("--out", *out, "Output .png, .svg or .pdf")->capture_default_str()->check(non_empty_path());
  cmd->add_option("--color", *color, "Colour mode: type, cluster or degree")->capture_default_str();
  cmd->add_flag("--no-contacts", *no_contacts, "Leave out the contact network");
  cmd->add_flag("--no-headings", *no_headings, "Leave out the heading marks (triangle vertex 0, disk axis)");
  cmd->add_option("--columns", *columns, "Cells per row")->capture_default_str()->check(CLI::Range(1, 12));
  cmd->add_option("--cell-px", *cell_px, "Side of a cell in pixels (PDF/SVG: points)")
      ->capture_default_str()
      ->check(CLI::Range(100, 2000));
  cmd->add_option("--font-scale", *font_scale, "Multiplies every text size")
      ->capture_default_str()
      ->check(finite_range(0.5, 4.0));
  cmd->add_option("--title", *title, "Title")->capture_default_str();
  add_dpi_option(cmd, *dpi);
  add_print_width_option(cmd, *width);
  cmd->callback([=, &exit_code] {
    // --width: the page is that wide at --dpi (300 by default); the cells follow from it.
    render::PrintSize print;
    if (!width->empty()) {
      if (cmd->count("--cell-px") > 0) throw InputError("--cell-px: not with --width, which sets the cells' size");
      print.width_cm = parse_print_width_cm(*width);
      if (*dpi > 0) print.dpi = *dpi;
      render::print_canvas_size(*width, print.width_cm, print.dpi, 1.0);
      *dpi = print.dpi;
    }
    render::GallerySpec spec;
    spec.cell_options.color = render::parse_color_mode(*color);
    spec.cell_options.contacts = !*no_contacts;
    spec.cell_options.headings = !*no_headings;
    spec.columns = *columns;
    spec.cell_px = *cell_px;
    spec.cell_options.font_scale = *font_scale;
    spec.title = *title;
    check_picture_output(*out);
    std::vector<LoadedState> loaded;
    for (const auto& in : *inputs) loaded.push_back(load_saved_state(in));
    std::vector<analysis::Analysis> analyses;
    for (const auto& l : loaded) analyses.push_back(analysis::analyse(l.state));
    std::vector<render::GallerySource> sources;
    for (std::size_t i = 0; i < loaded.size(); ++i) {
      std::string label = std::filesystem::path((*inputs)[i]).filename().string();
      if (label.empty()) label = std::filesystem::path((*inputs)[i]).parent_path().filename().string();
      if (loaded[i].config) {
        label = loaded[i].config->mixture + " · μ₁/μ₂ = " + ratio_text(loaded[i].config->dipole_ratio) +
                " · φ₁/φ₂ = " + ratio_text(loaded[i].config->mix_ratio);
      }
      sources.push_back({&loaded[i].state, &analyses[i], label});
    }
    const auto picks = render::pick_gallery_clusters(sources);
    if (std::none_of(picks.begin(), picks.end(), [](const render::GalleryPick& p) { return p.cluster >= 0; }))
      throw InputError("gallery: no cluster of 3 or more grains in the given states");
    std::vector<render::GalleryItem> items;
    for (const auto& p : picks) {
      if (p.cluster >= 0) items.push_back({sources[p.source].state, sources[p.source].analysis, p.cluster, p.category, p.detail});
      else items.push_back({nullptr, nullptr, -1, p.category, p.detail});
      std::string one_line = p.detail;
      std::replace(one_line.begin(), one_line.end(), '\n', ' ');
      std::fprintf(stderr, "gallery: %-24s %s\n", p.category.c_str(), one_line.c_str());
    }
    render::Renderer renderer(64, 64, 4);
    render::Canvas canvas;
    try {
      canvas = print.on() ? render::print_gallery(renderer.fonts(), spec, items, print)
                          : render::layout_gallery(renderer.fonts(), spec, items);
    } catch (const InputError& e) {
      if (!print.on()) throw;
      throw InputError("--width " + *width + ": " + e.what());
    }
    try {
      render::write_picture(*out, renderer, canvas.list, canvas.width, canvas.height, spec.cell_options.background,
                            render::PngOptions{false, false, *dpi});
    } catch (const RuntimeFailure& e) {
      throw InputError(std::string("--out: ") + e.what());
    }
    const auto shown = std::count_if(items.begin(), items.end(), [](const render::GalleryItem& i) { return i.cluster >= 0; });
    std::fprintf(stderr, "magrains: wrote %s (%dx%d, %ld clusters, %ld categories none found)\n", out->c_str(),
                 canvas.width, canvas.height, static_cast<long>(shown), static_cast<long>(items.size()) - static_cast<long>(shown));
    exit_code = 0;
  });
}

}  // namespace mg::cli
