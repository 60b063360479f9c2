// magrains.Config: a resolved scene (scene/config.hpp), made by run::resolve_scene from a
// TOML file, TOML text or the default scene, a seed and "key=value" overrides: what the
// command line's [CONFIG] --seed --set give, with the same messages.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "run/scene_source.hpp"
#include "scene/config.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mg::python {

void bind_config(py::module_& m) {
  py::class_<SceneConfig>(m, "Config", "A resolved, validated scene (configs/default.toml lists every key)")
      .def_property_readonly("toml", [](const SceneConfig& c) { return to_toml(c); },
                             "The whole scene as TOML: what a run folder's config.toml holds")
      .def_readonly("mixture", &SceneConfig::mixture)
      .def_property_readonly("n_grains", &SceneConfig::total_grains)
      .def_property_readonly("n_type1", &SceneConfig::n_type1)
      .def_readonly("seed", &SceneConfig::seed)
      .def_readonly("dipole_ratio", &SceneConfig::dipole_ratio, "mu_1/mu_2")
      .def_readonly("mix_ratio", &SceneConfig::mix_ratio, "phi_1/phi_2 = N_1/N_2")
      .def("__repr__", [](const SceneConfig& c) {
        return "<magrains.Config: " + c.mixture + ", N = " + std::to_string(c.total_grains()) +
               ", mu_1/mu_2 = " + std::to_string(c.dipole_ratio) + ", seed " + std::to_string(c.seed) + ">";
      });

  m.def("_resolve_config",
        [](const std::string& path, const std::optional<std::string>& toml, const std::string& toml_name,
           const std::optional<std::int64_t>& seed, const std::vector<std::string>& sets) {
          run::SceneSource source;
          source.config_path = path, source.toml = toml, source.toml_name = toml_name;
          source.seed = seed, source.sets = sets;
          return run::resolve_scene(source);
        },
        "path"_a, "toml"_a, "toml_name"_a, "seed"_a, "sets"_a,
        "run::resolve_scene: a TOML file (path), TOML text (toml) or the default scene, with --seed and --set");
}

}  // namespace mg::python
