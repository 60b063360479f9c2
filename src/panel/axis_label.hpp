#pragma once
// Axis labels of panel grids as a reader writes them: "μ₁/μ₂ = 5", "φ₁/φ₂ = 0.053",
// "P = 10 steps", "ν = 0.5", "Δt = 0.002 s", "DD" (a mixture is its own label), and any other
// scene key by its name with the unit its suffix names ("t_off_s" -> "t off = 10 s").
// Numbers print in their shortest exact form (core/number_text.hpp).

#include <string>
#include <string_view>

namespace mg::panel {

// A scene value given as TOML text ("0.053", "\"coulomb\"", "5", "true") as a reader reads it:
// "0.053", "coulomb", "5", "true". Text that is not one TOML value is returned as it is.
std::string value_text(std::string_view toml_value);

// "<symbol> = <value>[ <unit>]" for a scene key ("propulsion.period_steps", "10" -> "P = 10
// steps"); scene.mixture gives the value alone.
std::string axis_label(const std::string& key, std::string_view toml_value);

}  // namespace mg::panel
