// magrains._magrains: the C++ half of the Python module `magrains` (docs/python.md); the
// package's __init__.py wraps it.
#include "python/bindings.hpp"

PYBIND11_MODULE(_magrains, m) {
  m.doc() = "magrains: self-assembly of self-propelled magnetic grains (the C++ libraries; see the magrains package)";
  m.attr("__version__") = MAGRAINS_VERSION;
  mg::python::bind_errors(m);
  mg::python::bind_state(m);
  mg::python::bind_config(m);
  mg::python::bind_run(m);
  mg::python::bind_simulation(m);
  mg::python::bind_render(m);
  mg::python::bind_tools(m);
}
