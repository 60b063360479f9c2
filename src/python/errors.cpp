// The errors of the libraries as Python exceptions, with the one line the command prints
// after "magrains: ": InputError (a bad config, key, file or argument; a ValueError) and
// RuntimeFailure (the environment: an unwritable folder, no GL; a RuntimeError).
#include <pybind11/pybind11.h>

#include "core/error.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace mg::python {

void bind_errors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<RuntimeFailure> runtime_failure(m, "RuntimeFailure", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(one_line(e.what()).c_str());
    } catch (const RuntimeFailure& e) {
      runtime_failure(one_line(e.what()).c_str());
    }
  });
}

}  // namespace mg::python
