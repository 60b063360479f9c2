#pragma once
// The parts of the Python module `magrains._magrains` (docs/python.md), each bound in its own
// file; module.cpp calls them in this order.

#include <pybind11/pybind11.h>

namespace mg::python {

void bind_errors(pybind11::module_& m);      // errors.cpp: InputError, RuntimeFailure
void bind_state(pybind11::module_& m);       // bind_state.cpp: State, read_state
void bind_config(pybind11::module_& m);      // bind_config.cpp: Config, resolving a scene
void bind_run(pybind11::module_& m);         // bind_run.cpp: run, RunResult, Analysis, analyse
void bind_simulation(pybind11::module_& m);  // bind_simulation.cpp: Simulation
void bind_render(pybind11::module_& m);      // bind_render.cpp: render
void bind_tools(pybind11::module_& m);       // bind_tools.cpp: sweep, panel

}  // namespace mg::python
