#include "check/check_run.hpp"

#include <algorithm>
#include <cstdio>

#include "check/check_case.hpp"
#include "check/check_cases.hpp"
#include "check/check_figures.hpp"
#include "check/check_render.hpp"
#include "check/check_tolerances.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "render/gl/renderer.hpp"
#include "run/batch.hpp"
#include "scene/config.hpp"

namespace mg::check {
namespace {

CaseReport judge_run(const CheckCase& c, const run::RunResult& r, render::Renderer& renderer, const Tolerances& tol,
                     const JudgeOptions& jo, bool& interrupted) {
  CaseReport rep;
  if (r.outcome.reason == physics::StopReason::Interrupted) {
    interrupted = true;
    rep = failed_run_case(c, "interrupted before the end of the run", nullptr, jo);
  } else if (r.outcome.reason == physics::StopReason::Unstable) {
    const CheckPicture pic = render_for_check(renderer, r.final_state, r.analysis);
    rep = failed_run_case(c, "run unstable: " + r.outcome.message, &pic.image, jo);
  } else {
    const CheckPicture pic = render_for_check(renderer, r.final_state, r.analysis);
    rep = judge_case(c, figures_of(r.analysis, r.final_state), pic.image, pic.grain_area_px(), tol, jo);
  }
  rep.simulate_s = r.outcome.wall_s;
  return rep;
}

}  // namespace

CheckSummary run_check(const CheckOptions& o) {
  // Everything that can be wrong with the input is found before any work starts.
  const Tolerances tol = load_tolerances(o.dir);
  const std::vector<CheckCase> cases = find_cases(o.dir);
  CheckSummary summary;
  summary.out_dir = o.out_dir.empty() ? o.dir / "check-out" : o.out_dir;
  summary.report = o.report.empty() ? summary.out_dir / "report.html" : o.report;
  validate_report_path(summary.report);
  std::vector<SceneConfig> configs;
  for (const CheckCase& c : cases) {
    configs.push_back(load_config_file(c.config.string()));
    configs.back().trajectory_every_steps = 0;  // a check writes no trajectory
  }

  JudgeOptions jo;
  jo.out_dir = summary.out_dir;
  jo.update = o.update;
  jo.update_hint = "magrains check " + o.dir.string() + " --update";

  const int jobs = std::clamp(o.jobs > 0 ? o.jobs : run::default_jobs(), 1, static_cast<int>(cases.size()));
  summary.cases.resize(cases.size());
  std::vector<bool> judged(cases.size(), false);
  {
    // The GL context is made here, in this thread, where every picture is drawn.
    render::Renderer renderer(tol.image_size_px, tol.image_size_px, kCheckMsaaSamples);
    summary.renderer = renderer.gl_description();
    Progress progress(o.update ? "check --update" : "check", "scenes", o.progress);
    std::vector<run::BatchJob> batch(cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) batch[i].config = configs[i], batch[i].label = cases[i].name;
    run::BatchOptions bo;
    bo.jobs = jobs;
    bo.interrupt = o.interrupt;
    bo.reuse = false;          // no run folders: every scene is simulated
    bo.stop_on_error = false;  // a scene that fails to run fails its case; the others go on
    int n = 0, bad = 0;
    bo.on_done = [&](std::size_t i, const run::RunResult* r, const std::string& error) {
      CaseReport rep = r ? judge_run(cases[i], *r, renderer, tol, jo, summary.interrupted)
                         : failed_run_case(cases[i], "run failed: " + error, nullptr, jo);
      if (rep.verdict == Verdict::Fail || rep.verdict == Verdict::Missing || rep.verdict == Verdict::Error) ++bad;
      progress.update(static_cast<double>(++n), static_cast<double>(cases.size()),
                      cases[i].name + " " + std::string(verdict_name(rep.verdict)) +
                          (bad ? ", " + std::to_string(bad) + " not passing" : ""));
      summary.cases[i] = std::move(rep);
      judged[i] = true;
    };
    if (run::run_batch(batch, bo).interrupted) summary.interrupted = true;
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (!judged[i]) summary.cases[i] = failed_run_case(cases[i], "not run: the check stopped early", nullptr, jo);
    progress.finish(std::to_string(cases.size()) + " scenes, " + std::to_string(jobs) + " at once");
  }

  ReportContext ctx{o.dir, o.update, tol, summary.renderer};
  write_report(summary.report, summary.cases, ctx);
  summary.exit_code = summary.interrupted ? kExitInterrupted : exit_status(summary.cases);
  return summary;
}

std::string summary_text(const CheckSummary& s) {
  std::string text;
  int counts[7] = {0, 0, 0, 0, 0, 0, 0};
  for (const CaseReport& c : s.cases) {
    ++counts[static_cast<int>(c.verdict)];
    char head[64];
    std::snprintf(head, sizeof head, "%-9s ", std::string(verdict_name(c.verdict)).c_str());
    text += head + c.name;
    if (c.messages.empty()) {
      char secs[32];
      std::snprintf(secs, sizeof secs, " (%.2f s)", c.simulate_s);
      text += secs;
    }
    for (std::size_t k = 0; k < c.messages.size(); ++k)
      text += (k == 0 ? ": " : "\n          ") + c.messages[k];
    text += "\n";
  }
  std::string tally;
  const Verdict order[] = {Verdict::Pass, Verdict::Fail, Verdict::Missing, Verdict::Error,
                           Verdict::Created, Verdict::Changed, Verdict::Unchanged};
  for (Verdict v : order)
    if (counts[static_cast<int>(v)])
      tally += (tally.empty() ? "" : ", ") + std::to_string(counts[static_cast<int>(v)]) + " " +
               std::string(verdict_name(v));
  text += "magrains check: " + tally + (s.interrupted ? " (interrupted)" : "") + "; report " + s.report.string() + "\n";
  return text;
}

}  // namespace mg::check
