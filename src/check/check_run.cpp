#include "check/check_run.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "check/check_case.hpp"
#include "check/check_cases.hpp"
#include "check/check_figures.hpp"
#include "check/check_render.hpp"
#include "check/check_tolerances.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "render/renderer.hpp"
#include "run/run_scene.hpp"
#include "scene/config.hpp"

namespace mg::check {
namespace {

// A finished simulation handed from a worker to the rendering thread.
struct Slot {
  std::optional<run::RunResult> result;
  std::string error;  // the exception of a run that threw
  bool done = false;
  bool taken = false;
};

// Simulates configs[i] for i taken in order by `jobs` threads; joins them on destruction.
class SimulationPool {
 public:
  SimulationPool(const std::vector<SceneConfig>& configs, int jobs, const std::atomic<bool>* interrupt)
      : configs_(configs), slots_(configs.size()), interrupt_(interrupt) {
    for (int j = 0; j < jobs; ++j) threads_.emplace_back([this] { work(); });
  }
  ~SimulationPool() {
    stop_ = true;
    for (std::thread& t : threads_) t.join();
  }
  // Blocks until some run not yet taken has finished; returns its index and result.
  std::size_t take(Slot& out) {
    std::unique_lock lock(mutex_);
    for (;;) {
      for (std::size_t i = 0; i < slots_.size(); ++i)
        if (slots_[i].done && !slots_[i].taken) {
          slots_[i].taken = true;
          out = std::move(slots_[i]);
          slots_[i].result.reset();
          return i;
        }
      ready_.wait(lock);
    }
  }

 private:
  void work() {
    for (;;) {
      const std::size_t i = next_++;
      if (i >= configs_.size()) return;
      Slot s;
      if (stop_) {
        s.error = "not run: the check stopped early";
      } else {
        try {
          run::RunOptions ro;
          ro.progress = false;
          ro.interrupt = interrupt_;
          s.result = run::run_scene(configs_[i], ro);
        } catch (const std::exception& e) {
          s.error = e.what();
        }
      }
      {
        std::lock_guard lock(mutex_);
        s.done = true;
        slots_[i] = std::move(s);
      }
      ready_.notify_one();
    }
  }

  const std::vector<SceneConfig>& configs_;
  std::vector<Slot> slots_;
  const std::atomic<bool>* interrupt_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<std::thread> threads_;
};

CaseReport judge_run(const CheckCase& c, run::RunResult& r, render::Renderer& renderer, const Tolerances& tol,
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

  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::clamp(o.jobs > 0 ? o.jobs : hw, 1, static_cast<int>(cases.size()));
  summary.cases.resize(cases.size());
  {
    SimulationPool pool(configs, jobs, o.interrupt);
    // The GL context is made here, in this thread, while the first scenes simulate.
    render::Renderer renderer(tol.image_size_px, tol.image_size_px, kCheckMsaaSamples);
    summary.renderer = renderer.gl_description();
    Progress progress(o.update ? "check --update" : "check", "scenes", o.progress);
    int bad = 0;
    for (std::size_t n = 0; n < cases.size(); ++n) {
      Slot slot;
      const std::size_t i = pool.take(slot);
      CaseReport rep = slot.result ? judge_run(cases[i], *slot.result, renderer, tol, jo, summary.interrupted)
                                   : failed_run_case(cases[i], "run failed: " + slot.error, nullptr, jo);
      if (rep.verdict == Verdict::Fail || rep.verdict == Verdict::Missing || rep.verdict == Verdict::Error) ++bad;
      progress.update(static_cast<double>(n + 1), static_cast<double>(cases.size()),
                      cases[i].name + " " + std::string(verdict_name(rep.verdict)) +
                          (bad ? ", " + std::to_string(bad) + " not passing" : ""));
      summary.cases[i] = std::move(rep);
    }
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
