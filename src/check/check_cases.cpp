#include "check/check_cases.hpp"

#include <algorithm>

#include "check/check_tolerances.hpp"
#include "core/error.hpp"

namespace mg::check {

CheckCase case_for(const std::filesystem::path& dir, const std::string& name) {
  return {name, dir / (name + ".toml"), dir / (name + ".golden.png"), dir / (name + ".golden.json")};
}

std::vector<CheckCase> find_cases(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(dir.string() + ": not a folder of scene configs");
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::filesystem::path& p = entry.path();
    const std::string file = p.filename().string();
    if (p.extension() != ".toml" || file.empty() || file[0] == '.') continue;
    if (file == kToleranceFileName) continue;
    if (!entry.is_regular_file(ec)) continue;
    names.push_back(p.stem().string());
  }
  if (ec) throw InputError(dir.string() + ": cannot list the folder: " + ec.message());
  if (names.empty())
    throw InputError(dir.string() + ": no scene config (*.toml besides check.toml) to check");
  std::sort(names.begin(), names.end());
  std::vector<CheckCase> cases;
  for (const std::string& n : names) cases.push_back(case_for(dir, n));
  return cases;
}

}  // namespace mg::check
