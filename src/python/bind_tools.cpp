// _sweep and _panel: `magrains sweep` and `magrains panel` as the tools layer runs them
// (sweep/sweep_file.hpp, panel/make_panel.hpp), in a worker thread, Ctrl-C stopping them.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "panel/make_panel.hpp"
#include "python/bindings.hpp"
#include "python/interruptible.hpp"
#include "sweep/sweep_file.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mg::python {

void bind_tools(py::module_& m) {
  m.def("_sweep",
        [](const std::string& file, const std::string& out, int jobs, const std::string& shard,
           const std::string& tables, bool dry_run) {
          sweep::SweepRequest request;
          request.file = file, request.out = out, request.jobs = jobs, request.shard = shard;
          request.tables = tables, request.dry_run = dry_run;
          const sweep::SweepFileResult r = run_interruptible([&](const std::atomic<bool>& interrupt) {
            request.interrupt = &interrupt;
            return sweep::run_sweep_file(request);
          });
          py::list points;
          for (const auto& p : r.points) points.append(p.name);
          py::dict d("points"_a = points, "ran"_a = r.outcome.ran, "skipped"_a = r.outcome.skipped,
                     "unstable"_a = r.outcome.unstable);
          d["tables"] = r.tables.empty() ? py::object(py::none()) : py::cast(r.tables);
          return d;
        },
        "file"_a, "out"_a, "jobs"_a, "shard"_a, "tables"_a, "dry_run"_a);

  m.def("_panel",
        [](panel::PanelRequest request) {
          const panel::PanelOutcome o = run_interruptible([&](const std::atomic<bool>& interrupt) {
            request.interrupt = &interrupt;
            return panel::make_panel(request);
          });
          return py::make_tuple(o.pictures, o.empty_cells, o.partial_cells);
        },
        "request"_a);

  py::class_<panel::PanelRequest>(m, "_PanelRequest")
      .def(py::init<>())
      .def_readwrite("grid", &panel::PanelRequest::grid)
      .def_readwrite("from_sweep", &panel::PanelRequest::from_sweep)
      .def_readwrite("rows", &panel::PanelRequest::rows)
      .def_readwrite("cols", &panel::PanelRequest::cols)
      .def_readwrite("pages", &panel::PanelRequest::pages)
      .def_readwrite("fixes", &panel::PanelRequest::fixes)
      .def_readwrite("seed", &panel::PanelRequest::seed)
      .def_readwrite("sweep_out", &panel::PanelRequest::sweep_out)
      .def_readwrite("out", &panel::PanelRequest::out)
      .def_readwrite("runs", &panel::PanelRequest::runs)
      .def_readwrite("reuse", &panel::PanelRequest::reuse)
      .def_readwrite("jobs", &panel::PanelRequest::jobs)
      .def_readwrite("no_simulate", &panel::PanelRequest::no_simulate)
      .def_readwrite("cell_px", &panel::PanelRequest::cell_px)
      .def_readwrite("font_scale", &panel::PanelRequest::font_scale)
      .def_readwrite("dpi", &panel::PanelRequest::dpi);
}

}  // namespace mg::python
