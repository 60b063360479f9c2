// run(config) -> RunResult, analyse(state) -> Analysis: one scene simulated and measured by
// run::run_scene, exactly as `magrains run` does (the same config and seed give the same
// final state, bit for bit), with the GIL released and Ctrl-C raising KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "analysis/analysis_json.hpp"
#include "python/analysis_arrays.hpp"
#include "python/bindings.hpp"
#include "python/interruptible.hpp"
#include "run/run_folder.hpp"
#include "run/run_scene.hpp"
#include "run/time_series.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mg::python {

py::array_t<std::int64_t> edge_array(const analysis::ContactGraph& g) {
  py::array_t<std::int64_t> out({static_cast<py::ssize_t>(g.edges.size()), py::ssize_t{2}});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    v(static_cast<py::ssize_t>(k), 0) = g.edges[k].first;
    v(static_cast<py::ssize_t>(k), 1) = g.edges[k].second;
  }
  return out;
}

py::object json_object(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

namespace {

py::array_t<std::int64_t> int_array(const std::vector<int>& values) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(values.size()));
  auto v = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) v(static_cast<py::ssize_t>(i)) = values[i];
  return out;
}

StateAnalysis analyse_state(const State& s) {
  return run_interruptible([&](const std::atomic<bool>&) { return StateAnalysis{analysis::analyse(s), s}; });
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<StateAnalysis>(m, "Analysis", "The analysis of one state: contact graph, degrees, clusters (docs/analysis.md)")
      .def_property_readonly("figures", [](const StateAnalysis& a) { return json_object(analysis::to_json(a.analysis).dump()); },
                             "Every figure, as summary.json's \"analysis\" (dict; \"clusters\" lists each cluster)")
      .def("__getitem__", [](const StateAnalysis& a, const std::string& key) {
        const py::object figures = json_object(analysis::to_json(a.analysis).dump());
        return py::object(figures[py::str(key)]);
      }, "key"_a, "One figure: figures[key]")
      .def_property_readonly("edges", [](const StateAnalysis& a) { return edge_array(a.analysis.graph); },
                             "Contacts: pairs of grain indices i < j, (E, 2) int64")
      .def_property_readonly("degree", [](const StateAnalysis& a) { return int_array(a.analysis.degree); },
                             "Contacts of each grain, (N,) int64")
      .def_property_readonly("cluster", [](const StateAnalysis& a) { return int_array(a.analysis.cluster); },
                             "Cluster of each grain (0 = the largest), (N,) int64")
      .def_readonly("state", &StateAnalysis::state, "The state analysed");

  py::class_<run::RunResult>(m, "RunResult", "One scene run to its stop: final state, analysis, time series")
      .def_readonly("config", &run::RunResult::config)
      .def_readonly("initial_state", &run::RunResult::initial_state)
      .def_readonly("state", &run::RunResult::final_state, "The final state")
      .def_property_readonly("stop_reason", [](const run::RunResult& r) { return physics::stop_reason_name(r.outcome.reason); },
                             "Why the run stopped: kinetic_energy, at_rest, t_max, unstable")
      .def_property_readonly("instability", [](const run::RunResult& r) { return r.outcome.message; },
                             "What went wrong, when stop_reason is unstable (else empty)")
      .def_property_readonly("analysis", [](const run::RunResult& r) { return StateAnalysis{r.analysis, r.final_state}; },
                             "The analysis of the final state (geometric contacts)")
      .def_property_readonly("edges", [](const run::RunResult& r) { return edge_array(r.analysis.graph); },
                             "Contacts of the final state, (E, 2) int64")
      .def_property_readonly("summary", [](const run::RunResult& r) { return json_object(run::summary_json(r)); },
                             "summary.json as a dict (without the manifest of files)")
      .def_property_readonly("series_csv", [](const run::RunResult& r) { return run::series_csv(r.series); },
                             "series.csv as text")
      .def("write", [](const run::RunResult& r, const std::filesystem::path& dir) { run::write_run_folder(dir, r); },
           "dir"_a, "Writes the run folder `magrains run --out DIR` writes: config.toml, summary.json, final.xyz, series.csv");

  m.def("_run",
        [](const SceneConfig& config, bool progress, const std::filesystem::path& trajectory) {
          return run_interruptible([&](const std::atomic<bool>& interrupt) {
            run::RunOptions opt;
            opt.progress = progress;
            opt.interrupt = &interrupt;
            opt.record_series = true;
            opt.trajectory_path = trajectory;
            return run::run_scene(config, opt);
          });
        },
        "config"_a, "progress"_a, "trajectory"_a);
  m.def("analyse", &analyse_state, "state"_a, "The analysis of any state (geometric contacts)");
}

}  // namespace mg::python
