// magrains.State: a state as numpy arrays (one row per grain), made by a run, read from an
// XYZ file, or built from arrays; every quantity in the units of scene/state.hpp.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "io/xyz.hpp"
#include "python/bindings.hpp"
#include "python/interruptible.hpp"
#include "run/saved_state.hpp"
#include "scene/state.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mg::python {
namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// A field of every grain as an (N,) array of T.
template <class T, class Field>
auto column_of(Field Grain::*field) {
  return [field](const State& s) {
    py::array_t<T> out(static_cast<py::ssize_t>(s.grains.size()));
    auto v = out.template mutable_unchecked<1>();
    for (std::size_t i = 0; i < s.grains.size(); ++i) v(static_cast<py::ssize_t>(i)) = static_cast<T>(s.grains[i].*field);
    return out;
  };
}
// Two fields of every grain as an (N, 2) float64 array.
auto pairs_of(double Grain::*x, double Grain::*y) {
  return [x, y](const State& s) {
    py::array_t<double> out({static_cast<py::ssize_t>(s.grains.size()), py::ssize_t{2}});
    auto v = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < s.grains.size(); ++i) {
      v(static_cast<py::ssize_t>(i), 0) = s.grains[i].*x;
      v(static_cast<py::ssize_t>(i), 1) = s.grains[i].*y;
    }
    return out;
  };
}

py::array shapes_of(const State& s) {
  py::list names;
  for (const Grain& g : s.grains) names.append(std::string(shape_name(g.shape)));
  return py::module_::import("numpy").attr("array")(names, "dtype"_a = "<U8");
}

// Checks that `a` holds n rows of `cols` numbers (cols 0: a vector of n), all finite.
void check_rows(const Doubles& a, py::ssize_t n, int cols, const char* name) {
  const bool ok = cols == 0 ? (a.ndim() == 1 && a.shape(0) == n) : (a.ndim() == 2 && a.shape(0) == n && a.shape(1) == cols);
  if (!ok)
    throw InputError(std::string("State: ") + name + ": expected shape (" + std::to_string(n) +
                     (cols == 0 ? ",)" : ", " + std::to_string(cols) + ")") + " like positions_d's rows");
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(a.data()[i])) throw InputError(std::string("State: ") + name + ": not a finite number at row " +
                                                      std::to_string(cols == 0 ? i : i / cols));
}

Shape shape_from(const py::handle& h, std::size_t row) {
  if (py::isinstance<py::str>(h)) {
    const std::string s = py::str(h);
    if (s == "disk" || s == "D") return Shape::disk();
    if (s == "triangle" || s == "T") return Shape::triangle();
  }
  throw InputError("State: shapes: row " + std::to_string(row) + ": expected \"disk\" or \"triangle\" (got " +
                   excerpt(one_line(py::str(py::repr(h)).cast<std::string>()), 40) + ")");
}

State state_from_arrays(const Doubles& positions_d, const Ints& types, const py::object& shapes,
                        const py::object& angles_rad, const py::object& mu, const py::object& velocities_dps,
                        const py::object& omegas_radps, int arena_sides, double arena_diameter_d, double time_s,
                        std::int64_t step) {
  if (positions_d.ndim() != 2 || positions_d.shape(1) != 2)
    throw InputError("State: positions_d: expected shape (N, 2), in d");
  const py::ssize_t n = positions_d.shape(0);
  check_rows(positions_d, n, 2, "positions_d");
  if (types.ndim() != 1 || types.shape(0) != n)
    throw InputError("State: types: expected shape (" + std::to_string(n) + ",) like positions_d's rows");
  if (arena_sides < 3) throw InputError("State: arena_sides: must be >= 3 (got " + std::to_string(arena_sides) + ")");
  if (!(arena_diameter_d > 0) || !std::isfinite(arena_diameter_d))
    throw InputError("State: arena_diameter_d: must be a finite number > 0");
  State s;
  s.arena.sides = arena_sides;
  s.arena.circumradius_d = arena_diameter_d / 2;
  s.time_s = time_s;
  s.step = step;
  s.grains.resize(static_cast<std::size_t>(n));
  const py::sequence shape_seq = shapes.is_none() ? py::sequence(py::list()) : py::sequence(shapes);
  if (!shapes.is_none() && static_cast<py::ssize_t>(py::len(shape_seq)) != n)
    throw InputError("State: shapes: expected " + std::to_string(n) + " entries like positions_d's rows");
  auto optional_rows = [&](const py::object& o, int cols, const char* name) -> std::optional<Doubles> {
    if (o.is_none()) return std::nullopt;
    Doubles a = Doubles::ensure(o);
    if (!a) throw InputError(std::string("State: ") + name + ": expected an array of numbers");
    check_rows(a, n, cols, name);
    return a;
  };
  const auto angles = optional_rows(angles_rad, 0, "angles_rad");
  const auto mus = optional_rows(mu, 0, "mu");
  const auto vel = optional_rows(velocities_dps, 2, "velocities_dps");
  const auto omega = optional_rows(omegas_radps, 0, "omegas_radps");
  for (py::ssize_t i = 0; i < n; ++i) {
    Grain& g = s.grains[static_cast<std::size_t>(i)];
    const std::int64_t t = types.at(i);
    if (t != 1 && t != 2)
      throw InputError("State: types: row " + std::to_string(i) + ": expected 1 or 2 (got " + std::to_string(t) + ")");
    g.type = static_cast<int>(t);
    g.shape = shapes.is_none() ? Shape::disk() : shape_from(shape_seq[static_cast<std::size_t>(i)], static_cast<std::size_t>(i));
    g.x_d = positions_d.at(i, 0), g.y_d = positions_d.at(i, 1);
    g.angle_rad = angles ? angles->at(i) : 0.0;
    g.mu = mus ? mus->at(i) : (g.type == 1 ? 1.0 : -1.0);
    if (vel) g.vx_dps = vel->at(i, 0), g.vy_dps = vel->at(i, 1);
    g.omega_radps = omega ? omega->at(i) : 0.0;
  }
  return s;
}

std::string xyz_text(const State& s) {
  std::ostringstream os;
  io::write_xyz_frame(os, s);
  return os.str();
}

}  // namespace

void bind_state(py::module_& m) {
  py::class_<State>(m, "State", "A state: one row per grain (positions in d, angles in rad, velocities in d/s)")
      .def(py::init(&state_from_arrays), "positions_d"_a, "types"_a, "shapes"_a = py::none(), py::kw_only(),
           "angles_rad"_a = py::none(), "mu"_a = py::none(), "velocities_dps"_a = py::none(),
           "omegas_radps"_a = py::none(), "arena_sides"_a = 40, "arena_diameter_d"_a = 45.0, "time_s"_a = 0.0,
           "step"_a = 0,
           "A state from arrays: positions_d (N, 2) in d, types (N,) 1 or 2, shapes (N,) \"disk\" or \"triangle\" "
           "(default disks); angles_rad, mu (signed dipole in units of mu_2; default +1 for type 1, -1 for type 2), "
           "velocities_dps (N, 2), omegas_radps; the arena of arena_sides sides and circumscribed diameter arena_diameter_d")
      .def_property_readonly("n", [](const State& s) { return s.grains.size(); }, "Number of grains")
      .def("__len__", [](const State& s) { return s.grains.size(); })
      .def_property_readonly("positions_d", pairs_of(&Grain::x_d, &Grain::y_d), "Centroids, (N, 2) float64, in d")
      .def_property_readonly("angles_rad", column_of<double>(&Grain::angle_rad),
                             "Angle of each body's +x axis (propulsion direction, a triangle's vertex 0), (N,) float64, in rad")
      .def_property_readonly("velocities_dps", pairs_of(&Grain::vx_dps, &Grain::vy_dps),
                             "Centroid velocities, (N, 2) float64, in d/s")
      .def_property_readonly("omegas_radps", column_of<double>(&Grain::omega_radps),
                             "Angular velocities, (N,) float64, in rad/s")
      .def_property_readonly("types", column_of<std::int64_t>(&Grain::type), "Dipole type of each grain, (N,) int64: 1 or 2")
      .def_property_readonly("mu", column_of<double>(&Grain::mu), "Signed dipole of each grain in units of mu_2, (N,) float64")
      .def_property_readonly("shapes", &shapes_of, "Shape of each grain, (N,) str: \"disk\" or \"triangle\"")
      .def_readonly("time_s", &State::time_s, "Simulated time, in s")
      .def_readonly("step", &State::step, "Steps taken")
      .def_property_readonly("arena_sides", [](const State& s) { return s.arena.sides; })
      .def_property_readonly("arena_diameter_d", [](const State& s) { return 2 * s.arena.circumradius_d; },
                             "Diameter of the arena's circumscribed circle, in d")
      .def("xyz", &xyz_text, "The state as one frame of extended XYZ text (docs/file-formats.md)")
      .def("write_xyz", [](const State& s, const std::filesystem::path& path) { io::write_xyz_file(path, s); }, "path"_a,
           "Writes the state as an extended XYZ file (atomically)")
      .def("__repr__", [](const State& s) {
        return "<magrains.State: " + std::to_string(s.grains.size()) + " grains, t = " + std::to_string(s.time_s) + " s>";
      });

  m.def("read_state", [](const std::filesystem::path& path) {
    return run_interruptible([&](const std::atomic<bool>&) { return run::load_saved_state(path).state; });
  }, "path"_a, "The state of a finished run folder (its final.xyz) or of an extended XYZ file (its last frame)");
}

}  // namespace mg::python
