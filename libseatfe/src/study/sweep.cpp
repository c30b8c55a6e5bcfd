#include "seatfe/study/sweep.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include "seatfe/core/error.hpp"
#include "seatfe/io/frame_json.hpp"
#include "seatfe/io/png_writer.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/seating.hpp"
#include "seatfe/study/seating_run.hpp"

namespace fs = std::filesystem;

namespace seatfe::study {
namespace {

/// An observer that only asks whether to stop (the sweep's signal).
struct StopPoll : solve::Observer {
  std::function<bool()> stop;
  bool stop_requested() override { return stop && stop(); }
};

/// Writes a file whole or not at all: into NAME.tmp, then renamed over NAME.
template <class Write>
void atomically(const std::string& path, Write write) {
  const std::string tmp = path + ".tmp";
  write(tmp);
  fs::rename(tmp, path);
}

}  // namespace

const char* to_string(SweepCaseResult::Status s) {
  switch (s) {
    case SweepCaseResult::Status::Done:
      return "done";
    case SweepCaseResult::Status::Skipped:
      return "done before";
    case SweepCaseResult::Status::Failed:
      return "failed";
    case SweepCaseResult::Status::Cancelled:
      return "cancelled";
    case SweepCaseResult::Status::NotRun:
      return "not run";
  }
  return "?";
}

std::string sweep_frame_path(const SweepOptions& o, const io::SweepCase& c) {
  return (fs::path(o.out_dir) / c.name / (c.name + ".json")).string();
}

SweepCaseResult run_sweep_case(const io::SweepPlan& plan, const io::SweepCase& c,
                               const SweepOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepCaseResult r;
  r.name = c.name;
  // the case as `seatfe run --spa A --sp2ba B --stature S --mass M` builds it (ST-5)
  SeatingCase sc = case_from_angles(c.spa_deg, c.sp2ba_deg, c.person.stature_m, c.person.mass_kg,
                                    o.data_dir + "/foam/seat_foam_estimated.csv");
  sc.name = c.name;
  sc.settle_time_s = plan.settle_s;
  if (plan.coarse) use_coarse_body(sc);
  if (plan.mesh_density != 1.0) scale_body_mesh(sc, plan.mesh_density);
  apply_calibration(
      o.calibration.empty() ? o.data_dir + "/calibration/seatfe_calibration.toml" : o.calibration,
      sc);
  SeatingModel s = build_seating_model(sc);
  StopPoll poll;
  poll.stop = o.stop;
  StudyHooks hooks;
  hooks.settle = [&](const solve::ExplicitSolver&) -> solve::Observer* { return &poll; };
  hooks.equilibrium = &poll;
  const StudyRun run = run_seating_study(
      s, plan.method == "explicit" ? StudyMethod::SettleOnly : StudyMethod::SettleThenEquilibrium,
      hooks, o.threads);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (run.settle.cancelled || run.equilibrium.cancelled) {
    r.status = SweepCaseResult::Status::Cancelled;
    return r;
  }
  if (!run.ok()) {
    r.status = SweepCaseResult::Status::Failed;
    r.error = !run.settle.ok ? run.settle.error : run.equilibrium.error;
    return r;
  }
  measure::Frame f = study_frame(s, run);
  f.trial_id = c.name;
  const fs::path dir = fs::path(o.out_dir) / c.name;
  fs::create_directories(dir);
  for (const auto& [code, map] : f.maps)
    io::write_pressure_png((dir / (c.name + "_" + code + ".png")).string(), map, 8, 0.0,
                           f.threshold_kpa);
  // the frame last and whole: its presence says the case is finished
  atomically(sweep_frame_path(o, c),
             [&](const std::string& tmp) { io::write_frame_json_file(f, tmp); });
  r.frame = std::move(f);
  return r;
}

NextCase all_cases_in_order(std::size_t count) {
  auto i = std::make_shared<std::size_t>(0);
  return [i, count]() -> std::optional<std::size_t> {
    if (*i >= count) return std::nullopt;
    return (*i)++;
  };
}

std::vector<SweepCaseResult> run_sweep(const io::SweepPlan& plan, const SweepOptions& o,
                                       NextCase next) {
  const auto cases = io::sweep_cases(plan);
  if (!next) next = all_cases_in_order(cases.size());
  std::vector<SweepCaseResult> out;
  fs::create_directories(o.out_dir);
  while (!(o.stop && o.stop())) {
    const auto i = next();
    if (!i) break;
    const io::SweepCase& c = cases.at(*i);
    SweepCaseResult r;
    r.name = c.name;
    const fs::path error_file = fs::path(o.out_dir) / c.name / "error.txt";
    if (fs::exists(sweep_frame_path(o, c))) {
      r.status = SweepCaseResult::Status::Skipped;
      r.frame = io::read_frame_json_file(sweep_frame_path(o, c));
    } else {
      if (o.report) o.report(c, false, nullptr);
      try {
        r = run_sweep_case(plan, c, o);
      } catch (const std::exception& e) {  // this case's input: recorded, the others go on
        r.status = SweepCaseResult::Status::Failed;
        r.error = e.what();
      }
      fs::create_directories(error_file.parent_path());
      fs::remove(error_file);
      if (r.status == SweepCaseResult::Status::Failed)
        atomically(error_file.string(),
                   [&](const std::string& tmp) { std::ofstream(tmp) << r.error << "\n"; });
    }
    if (o.report) o.report(c, true, &r);
    out.push_back(std::move(r));
    if (out.back().status == SweepCaseResult::Status::Cancelled) break;
  }
  return out;
}

std::vector<SweepCaseResult> collect_sweep_results(const io::SweepPlan& plan,
                                                   const SweepOptions& o) {
  std::vector<SweepCaseResult> out;
  for (const io::SweepCase& c : io::sweep_cases(plan)) {
    SweepCaseResult r;
    r.name = c.name;
    const fs::path error_file = fs::path(o.out_dir) / c.name / "error.txt";
    if (fs::exists(sweep_frame_path(o, c))) {
      r.frame = io::read_frame_json_file(sweep_frame_path(o, c));
    } else if (fs::exists(error_file)) {
      r.status = SweepCaseResult::Status::Failed;
      std::ifstream f(error_file);
      std::getline(f, r.error);
    } else {
      r.status = SweepCaseResult::Status::NotRun;
    }
    out.push_back(std::move(r));
  }
  return out;
}

void write_sweep_results(const std::string& path, const std::vector<io::SweepCase>& cases,
                         const std::vector<SweepCaseResult>& results) {
  // the columns: the inputs, then every measure any finished case has, in first-seen order
  std::vector<std::string> cols;
  std::set<std::string> seen;
  auto add = [&](const std::string& k) {
    if (seen.insert(k).second) cols.push_back(k);
  };
  for (const auto& r : results)
    if (r.frame) {
      if (r.frame->forces)
        for (const auto& [k, v] : measure::force_fields(*r.frame->forces)) add(k);
      for (const auto& [k, v] : r.frame->metrics) add(k);
    }
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
  atomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp);
    if (!f) throw InputError(tmp, "cannot open the file for writing");
    f.precision(10);
    f << "case,person,label,stature_m,mass_kg,SPA_deg,SP2BA_deg,status,error";
    for (const auto& k : cols) f << "," << k;
    f << "\n";
    for (const auto& r : results) {
      const io::SweepCase* c = nullptr;
      for (const auto& x : cases)
        if (x.name == r.name) c = &x;
      if (!c) continue;
      std::string err = r.error;
      for (char& ch : err)
        if (ch == '"' || ch == '\n' || ch == ',') ch = ' ';
      f << c->name << "," << c->person.id << ",\"" << c->person.label << "\","
        << c->person.stature_m << "," << c->person.mass_kg << "," << c->spa_deg << ","
        << c->sp2ba_deg << "," << to_string(r.status) << ",\"" << err << "\"";
      for (const auto& k : cols) {
        f << ",";
        if (r.frame)
          if (const auto v = r.frame->get(k)) f << *v;
      }
      f << "\n";
    }
    if (!f) throw InputError(tmp, "write failed");
  });
}

}  // namespace seatfe::study
