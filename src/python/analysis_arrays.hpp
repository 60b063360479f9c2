#pragma once
// An analysis (analysis/analysis.hpp) as Python sees it: with the state it measured, so that
// its contact graph can carry each grain's type and position.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "analysis/analysis.hpp"
#include "scene/state.hpp"

namespace mg::python {

struct StateAnalysis {
  analysis::Analysis analysis;
  State state;
};

// The contact graph's edges (i < j, sorted), (E, 2) int64.
pybind11::array_t<std::int64_t> edge_array(const analysis::ContactGraph& g);
// A JSON text as the Python object json.loads makes of it.
pybind11::object json_object(const std::string& text);

}  // namespace mg::python
