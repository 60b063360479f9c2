#include "sweep/run_record.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "analysis/analysis.hpp"
#include "core/error.hpp"
#include "core/fnv_hash.hpp"
#include "core/text_file.hpp"
#include "physics/simulation.hpp"
#include "run/run_folder.hpp"
#include "run/saved_state.hpp"
#include "scene/config.hpp"

namespace mg::sweep {
namespace fs = std::filesystem;
namespace {

bool is_stop_reason_name(const std::string& s) {
  using physics::StopReason;
  for (StopReason x : {StopReason::None, StopReason::KineticEnergy, StopReason::AtRest, StopReason::TimeLimit,
                       StopReason::Interrupted, StopReason::Unstable})
    if (physics::stop_reason_name(x) == s) return true;
  return false;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

bool run_finished(const fs::path& dir, const std::string& hash) {
  return run::run_folder_finished(dir, hash) && fs::exists(dir / kPointFile);
}

std::string point_json(const SweepPoint& p) {
  nlohmann::ordered_json j;
  j["point"] = p.group;
  j["run"] = p.name;
  j["index"] = p.index;
  j["seed"] = p.seed;
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (const auto& [k, v] : p.axes) axes.push_back({k, v});
  j["axes"] = axes;
  j["config_hash"] = p.hash;
  j["point_hash"] = p.group_hash;
  return j.dump(2) + "\n";
}

std::optional<RunRecord> read_run_record(const fs::path& dir) {
  const auto hash = read_whole_file(dir / kHashFile, kMaxRunRecordBytes);
  const auto config = read_whole_file(dir / "config.toml", kMaxRunRecordBytes);
  const auto point = read_whole_file(dir / kPointFile, kMaxRunRecordBytes);
  const auto summary = read_whole_file(dir / "summary.json", kMaxRunRecordBytes);
  if (!hash || !config || !point || !summary || !run::run_folder_finished(dir)) return std::nullopt;
  if (trim(*hash) != fnv1a_hex(*config)) return std::nullopt;  // config.toml changed since the run
  RunRecord r;
  r.dir = dir;
  r.hash = trim(*hash);
  try {
    const auto pj = nlohmann::json::parse(*point);
    const auto sj = nlohmann::json::parse(*summary);
    if (pj.at("config_hash").get<std::string>() != r.hash) return std::nullopt;
    r.group = pj.at("point").get<std::string>();
    r.group_hash = pj.at("point_hash").get<std::string>();
    r.seed = pj.at("seed").get<std::uint64_t>();
    for (const auto& kv : pj.at("axes")) r.axes.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
    r.mixture = sj.at("mixture").get<std::string>();
    r.dipole_ratio = sj.at("dipole_ratio").get<double>();
    r.mix_ratio = sj.at("mix_ratio").get<double>();
    r.n_grains = sj.at("n_grains").get<int>();
    r.n_type1 = sj.at("n_type1").get<int>();
    r.steps = sj.at("steps").get<long long>();
    r.simulated_time_s = sj.at("simulated_time_s").get<double>();
    r.stop_reason = sj.at("stop_reason").get<std::string>();
    r.wall_seconds = sj.at("wall_seconds").get<double>();
    if (sj.contains("cpu_seconds")) r.cpu_seconds = sj.at("cpu_seconds").get<double>();
    const auto& a = sj.at("analysis");
    r.k = a.at("mean_degree").get<double>();
    r.k1 = a.at("mean_degree_type1").get<double>();
    r.k2 = a.at("mean_degree_type2").get<double>();
    r.contacts = a.at("edge_count").get<int>();
    r.mixed_contacts = a.at("mixed_contacts").get<int>();
    r.cluster_count = a.at("cluster_count").get<int>();
    r.largest_cluster = a.at("largest_cluster").get<int>();
    r.monomer_fraction = a.at("monomer_fraction").get<double>();
    r.dimer_fraction = a.at("dimer_fraction").get<double>();
    for (int c = 0; c < 5; ++c) r.shape_counts[c] = a.at("shape_counts").at(kShapeNames[c]).get<int>();
    r.psi4 = a.at("psi4").get<double>();
    r.psi6 = a.at("psi6").get<double>();
    r.psi4_local = a.at("psi4_local").get<double>();
    r.psi6_local = a.at("psi6_local").get<double>();
    r.size_histogram = a.at("size_histogram").get<std::vector<int>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError((dir / "summary.json").string() + ": unreadable run record (" + e.what() + ")");
  }
  // The strings copied into the tables, checked against their schemas
  // (docs/schemas/summary.schema.json, point.json as point_json() writes it).
  auto refuse = [&](const char* file, const char* key, const std::string& value, const std::string& expected) {
    throw InputError(one_line((dir / file).string() + ": " + key + " \"" + excerpt(value) + "\" is not " + expected));
  };
  if (std::find(kMixtures.begin(), kMixtures.end(), r.mixture) == kMixtures.end())
    refuse("summary.json", "mixture", r.mixture, "one of DD, TT, DT, TD");
  if (!is_stop_reason_name(r.stop_reason))
    refuse("summary.json", "stop_reason", r.stop_reason, "one of none, kinetic_energy, at_rest, t_max, interrupted, unstable");
  if (!is_fnv1a_hex(r.group_hash)) refuse(kPointFile, "point_hash", r.group_hash, "16 hexadecimal digits");
  if (r.group.empty() || has_control_character(r.group)) refuse(kPointFile, "point", r.group, "a one-line name");
  for (const auto& [key, label] : r.axes)
    if (has_control_character(key) || has_control_character(label))
      refuse(kPointFile, "axes", key + " = " + label, "a one-line key and label");
  return r;
}

namespace {

[[noreturn]] void refuse_final_state(const fs::path& dir, const std::string& what, const std::string& got) {
  throw InputError(one_line((dir / "final.xyz").string() + ": --reanalyse: " + what + " (got " + got + ")"));
}

}  // namespace

void refuse_unreadable_final_state(const fs::path& dir) {
  if (!fs::exists(dir / kPointFile) || !fs::exists(dir / run::kSummaryFile)) return;
  if (const auto why = run::unfinished_reason(dir); why && why->find("final.xyz") != std::string::npos)
    refuse_final_state(dir, "not the run's final state", *why);
}

void reanalyse_run_record(RunRecord& r) {
  const run::LoadedState loaded = run::load_saved_state(r.dir);  // final.xyz, config.toml
  const State& s = loaded.state;
  const std::string grains = std::to_string(s.grains.size());
  if (static_cast<int>(s.grains.size()) != r.n_grains)
    refuse_final_state(r.dir, "grain count is not summary.json's n_grains = " + std::to_string(r.n_grains), grains);
  if (loaded.config && loaded.config->total_grains() != r.n_grains)
    refuse_final_state(r.dir, "grain count is not config.toml's " + std::to_string(loaded.config->total_grains()),
                       grains);
  const analysis::Analysis a = analysis::analyse(s);
  if (a.n_type1 != r.n_type1)
    refuse_final_state(r.dir, "type-1 grains are not summary.json's n_type1 = " + std::to_string(r.n_type1),
                       std::to_string(a.n_type1));
  // The fields read_run_record takes from summary.json's "analysis", from the same Analysis
  // that run/run_scene.cpp writes there (to_json), so an unchanged analysis gives equal bytes.
  r.k = a.mean_degree;
  r.k1 = a.mean_degree_type1;
  r.k2 = a.mean_degree_type2;
  r.contacts = static_cast<int>(a.graph.edges.size());
  r.mixed_contacts = a.mixed_contacts;
  r.cluster_count = a.cluster_count;
  r.largest_cluster = a.largest_cluster;
  r.monomer_fraction = a.monomer_fraction;
  r.dimer_fraction = a.dimer_fraction;
  for (int c = 0; c < 5; ++c) r.shape_counts[c] = a.shape_counts[c];
  r.psi4 = a.psi4;
  r.psi6 = a.psi6;
  r.psi4_local = a.psi4_local;
  r.psi6_local = a.psi6_local;
  r.size_histogram = a.size_histogram;
}

}  // namespace mg::sweep
