// seatfe solve DECK: read a keyword deck, run it, write VTU/PVD and a JSON summary.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "lcm_publisher.hpp"
#include "options.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/element/solid_block.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/unit_systems.hpp"
#include "seatfe/io/vtu_writer.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "state_sink.hpp"
#include "summary.hpp"
#include "terminal_progress.hpp"

namespace seatfe::cli {

namespace fs = std::filesystem;

namespace {

/// What a run of a deck ended with: status, time, dynamic relaxation, energies, the largest
/// displacement, reactions and contact forces, wall time and the output folder.
void print_report(const Model& model, const solve::RunResult& r, const SummaryInfo& info,
                  bool quasi_static, const std::vector<double>& u, long max_dr_cycles,
                  const fs::path& out_dir) {
  std::printf("seatfe solve: %s (%s)\n", r.ok ? "finished" : "FAILED", info.solver.c_str());
  std::printf("  units           %s\n", info.units.c_str());
  if (!r.ok)
    std::fprintf(stderr,
                 "seatfe solve: solver failure: %s\n  last good state written (time %.6g)\n",
                 r.error.c_str(), r.time);
  if (quasi_static)
    std::printf("  final time      %.6g in %ld load steps\n", r.time, r.cycles);
  else
    std::printf("  final time      %.6g s in %ld cycles (last dt %.4g s)\n", r.time, r.cycles,
                r.dt);
  if (model.controls.dynamic_relaxation && !quasi_static) {
    std::printf("  dyn. relaxation %s after %ld cycles\n",
                r.dr_converged ? "converged" : "NOT converged", r.dr_cycles);
    if (!r.dr_converged && r.dr_cycles >= max_dr_cycles)
      std::fprintf(stderr,
                   "seatfe solve: dynamic relaxation stopped unconverged at its bound of %ld "
                   "cycles (DRTERM not reached; loosen DRTOL or set DRTERM)\n",
                   max_dr_cycles);
  }
  std::printf("  energy          kinetic %.6g  internal %.6g  external work %.6g  damping %.6g",
              r.energy.kinetic, r.energy.internal, r.energy.external_work, r.energy.damping);
  if (std::isfinite(r.energy.balance_error))
    std::printf("  (balance error %.3g)\n", r.energy.balance_error);
  else
    std::printf("  (balance not computed in dynamic relaxation)\n");
  double umax = 0.0;
  for (std::size_t i = 0; i + 2 < u.size(); i += 3)
    umax = std::max(umax, std::sqrt(u[i] * u[i] + u[i + 1] * u[i + 1] + u[i + 2] * u[i + 2]));
  std::printf("  max displacement %.6g mm\n", umax);
  for (const auto& rr : r.reactions)
    std::printf("  reaction        %s set %lld: (%.6g, %.6g, %.6g) N\n", rr.kind.c_str(),
                static_cast<long long>(rr.set_id), rr.force.x(), rr.force.y(), rr.force.z());
  for (const auto& c : r.contacts)
    std::printf(
        "  %-15s %lld: force on master (%.6g, %.6g, %.6g) N, %d nodes in contact, "
        "%d sliding, max penetration %.3g mm\n",
        c.kind == "contact" ? "contact" : "rigid wall", static_cast<long long>(c.id),
        c.force_on_master.x(), c.force_on_master.y(), c.force_on_master.z(), c.active_nodes,
        c.sliding_nodes, c.max_penetration);
  std::printf("  wall time       %.3f s on %d thread(s)\n  output          %s\n", info.wall_s,
              info.threads, out_dir.string().c_str());
}

// The keywords of the reader's registry, for the help's footer.
std::string keyword_list() {
  std::string list =
      "keywords read (--keywords: the cards of each; _TITLE where the manual has it):";
  for (const char* const* k = io::supported_keywords(); *k; ++k) list += std::string(" ") + *k;
  return list;
}

// The user guide's keyword table, from the reader's own catalogue.
void print_keyword_table() {
  std::printf("| keyword | _TITLE | cards read (the manual's fields); refused |\n|---|---|---|\n");
  for (const auto& k : io::keyword_catalogue())
    if (!k.refused)
      std::printf("| `*%s` | %s | %s |\n", k.keyword.c_str(), k.title ? "yes" : "",
                  k.cards.c_str());
  std::printf(
      "\nRefused by name, with the reason the error gives:\n\n| keyword | why |\n|---|---|\n");
  for (const auto& k : io::keyword_catalogue())
    if (k.refused) std::printf("| `*%s` | %s |\n", k.keyword.c_str(), k.cards.c_str());
}

}  // namespace

/// The command line of `seatfe solve`.
struct SolveArgs {
  std::string deck, out;
  io::ReadOptions ro;
  int threads = 0;
  io::VtuEncoding vtu_format = io::VtuEncoding::Binary;
  bool quiet = false, vtu = true, force_qs = false, force_ex = false, iterative = false,
       direct = false;
  int steps = 0;
  std::string lcm_config, lcm_trial = "run", log_text = "quiet", vtu_text = "binary";
  LcmOptions lcm;
  bool keywords = false;
};

/// The command line into `a`; -1 to go on, else the exit code (parse()).
int parse_solve_args(const std::vector<std::string>& args, SolveArgs& a) {
  auto& [deck, out, ro, threads, vtu_format, quiet, vtu, force_qs, force_ex, iterative, direct,
         steps, lcm_config, lcm_trial, log_text, vtu_text, lcm, keywords] = a;
  (void)vtu_format;
  const auto app = make_app(
      "seatfe solve",
      "Runs an LS-DYNA keyword deck with the explicit solver (dynamic relaxation first when the "
      "deck asks for it), or quasi-statically (Newton, KINSOL) when the deck has "
      "*CONTROL_IMPLICIT_GENERAL with IMFLAG 1 or --quasi-static is given, and writes, in the "
      "output folder, NAME.pvd + NAME_NNNN.vtu (states for ParaView: displacement, velocity, "
      "stress) and summary.json (final time, energies, reaction forces per set, wall time).");
  app->add_option("deck", deck, "the keyword deck")->type_name("DECK");
  app->add_option("--out", out, "output folder (default: NAME_out beside the deck)")
      ->type_name("DIR");
  app->add_flag("--skip-unsupported", ro.skip_unsupported,
                "skip keywords seatfe does not support (each is listed)");
  app->add_flag("--keywords", keywords,
                "the table of supported keywords and the cards read (Markdown)");
  app->add_option("--units", ro.units,
                  "the deck's units, converted on reading: mm-s-t-N (seatfe's own, the "
                  "default), mm-ms-kg-kN, mm-ms-g-N, mm-s-kg-mN, m-s-kg-N, cm-s-g-dyn, "
                  "in-s-lbfs2/in-lbf; outputs are in mm, s, t, N, MPa")
      ->check(parses_as([](const std::string& u) { io::unit_system(u); }))
      ->type_name("SYSTEM");
  app->add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(whole_in(1, 4096))
      ->type_name("N")
      ->default_str("");
  app->add_flag("--quasi-static", force_qs, "solve for static equilibrium (load steps, Newton)");
  app->add_flag("--explicit", force_ex, "explicit dynamics even if the deck asks for implicit");
  app->add_option("--steps", steps,
                  "quasi-static: initial number of load steps (default: ENDTIM/DT0 or 10)")
      ->check(whole_in(1, 100000000))
      ->type_name("N")
      ->default_str("");
  app->add_flag("--iterative", iterative,
                "quasi-static: GMRES with a smoothed-aggregation multigrid preconditioner "
                "instead of the sparse Cholesky (for models too large to factorise)");
  app->add_flag("--direct", direct,
                "quasi-static: the sparse Cholesky whatever the model's size (default: the "
                "Cholesky unless its predicted cost or memory is past the multigrid's "
                "crossover; the choice is reported)");
  app->add_flag("!--no-vtu", vtu, "write only the summary");
  app->add_option("--vtu-format", vtu_text,
                  "binary (appended), zlib (appended, compressed) or ascii")
      ->check(parses_as([](const std::string& v) { vtu_encoding(v); }))
      ->type_name("F");
  add_lcm_options(*app, lcm);
  app->add_option("--log", log_text,
                  "the solvers' diagnostics on stderr: quiet, info, stats (linear algebra "
                  "costs), debug, trace (KINSOL's lines)")
      ->check(parses_as([](const std::string& l) { solve::parse_log_level(l); }))
      ->type_name("LEVEL");
  app->add_option("--config", lcm_config,
                  "configuration name in the messages (default: the deck's name)")
      ->type_name("NAME");
  app->add_option("--trial", lcm_trial, "trial id in the messages")->type_name("ID");
  app->add_flag("--quiet", quiet, "no progress on the terminal");
  app->footer(
      "exit codes: 0 ok, 1 usage, 2 input error, 3 solver failure (the last good state "
      "is written), 4 output error\n\n" +
      keyword_list());
  return parse(*app, args);
}

namespace {

/// The deck read, and its initial penetrations of interfaces with IGNORE = 0 pushed out (slave
/// nodes moved onto the surface); -1, or the exit code of an input error.
int read_deck(SolveArgs& sa, Model& model, std::vector<contact::InitialPenetration>& pushed) {
  std::vector<SkippedKeyword> skipped;  // listed even when a later card stops the read
  sa.ro.skipped = &skipped;
  try {
    model = io::read_keyword_file(sa.deck, sa.ro);
  } catch (const InputError& e) {
    print_skipped("seatfe solve", skipped);
    std::fprintf(stderr, "seatfe solve: input error: %s\n", e.what());
    return kInputError;
  }
  print_skipped("seatfe solve", model.skipped);
  try {
    pushed = contact::push_out_initial_penetrations(model);
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe solve: input error: %s\n", e.what());
    return kInputError;
  }
  for (std::size_t k = 0; k < pushed.size() && k < 10; ++k)
    std::fprintf(stderr, "seatfe solve: %s: node %lld penetrated %.4g mm, moved onto the surface\n",
                 pushed[k].where.c_str(), static_cast<long long>(pushed[k].node_id),
                 pushed[k].depth);
  if (pushed.size() > 10)
    std::fprintf(stderr, "seatfe solve: ... %zu initially penetrating nodes moved in all\n",
                 pushed.size());
  return -1;
}

/// One solve of a read deck: the model, where it writes, and what it reports.
struct DeckRun {
  const SolveArgs& sa;
  const Model& model;
  std::vector<contact::InitialPenetration> pushed;
  std::string name;
  fs::path out_dir;
  bool quasi_static = false;
  std::chrono::steady_clock::time_point wall0;
  TerminalProgress& tp;
  std::string linear_solver, linear_choice;  // quasi-static: the solver and why (QS-3h)

  /// the solver's run with the sink, and the live publisher beside it when asked for
  template <class Solver, class S>
  solve::RunResult run(Solver& solver, S& sink) const {
    const LcmOptions& lcm = sa.lcm;
    if (lcm.url.empty() && lcm.log.empty()) return solver.run(&sink);
    LcmPublisher pub(
        lcm.url, sa.lcm_config.empty() ? name : sa.lcm_config, sa.lcm_trial, lcm.rate_hz,
        model.controls.end_time,
        [&solver] {
          return solver.contact() ? solver.contact()->results()
                                  : std::vector<contact::InterfaceResult>{};
        },
        lcm.log);
    TeeObserver tee({&sink, &pub});
    solve::RunResult rr = solver.run(&tee);
    pub.finish(solve::Progress{quasi_static ? "quasi-static" : "transient", rr.time,
                               model.controls.end_time, rr.cycles, rr.dt, rr.energy, 0.0},
               rr.ok);
    const std::string where = lcm.url + (lcm.url.empty() || lcm.log.empty() ? "" : " and ") +
                              (lcm.log.empty() ? "" : "the log " + lcm.log);
    std::fprintf(stderr, "seatfe solve: published %ld status and %ld force messages on %s\n",
                 pub.status_sent(), pub.forces_sent(), where.c_str());
    if (pub.not_sent() > 0)
      std::fprintf(stderr,
                   "seatfe solve: %ld of those messages could not be sent (the connection was "
                   "lost); the outputs are written\n",
                   pub.not_sent());
    return rr;
  }

  /// the summary (summary.json and the terminal), the last state written where it failed
  template <class Solver, class S>
  int report(const solve::RunResult& r, const Solver& solver, S& sink,
             const std::vector<double>& v_final) const {
    tp.finish();
    SummaryInfo info;
    info.deck = sa.deck;
    info.units = std::string("mm, s, t, N, MPa") +
                 (sa.ro.units.empty() || sa.ro.units == "mm-s-t-N"
                      ? ""
                      : " (the deck in " + sa.ro.units + ", converted on reading)");
    info.status = r.ok ? "ok" : "failed";
    info.error = r.error;
    info.threads = omp_get_max_threads();
    info.solver = quasi_static ? "quasi-static" : "explicit";
    info.linear_solver = linear_solver;
    info.linear_solver_choice = linear_choice;
    info.pushed_out = pushed.size();
    if (const auto* cs = solver.contact()) info.initial_penetrations = cs->initial_penetrations();
    info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!r.ok) sink.write_state(r.time, solver.displacement(), quasi_static ? nullptr : &v_final);
    write_summary((out_dir / "summary.json").string(), model, r, info);
    print_report(model, r, info, quasi_static, solver.displacement(),
                 solve::ExplicitOptions{}.max_dr_cycles, out_dir);
    return r.ok ? kOk : kSolverFailure;
  }

  /// static equilibrium by load steps and Newton (QS-1)
  int quasi_static_solve() {
    solve::QuasiStaticOptions qo;
    qo.threads = sa.threads;
    qo.linear_solver = sa.iterative ? solve::LinearSolverKind::Iterative
                       : sa.direct  ? solve::LinearSolverKind::Direct
                                    : solve::LinearSolverKind::Automatic;
    qo.initial_steps = sa.steps > 0 ? sa.steps : solve::initial_steps_of(model);
    solve::QuasiStaticSolver solver(model, qo);
    Sink<solve::QuasiStaticSolver> sink(model, solver, out_dir, name, sa.vtu, tp);
    sink.set_encoding(sa.vtu_format);
    if (!sa.quiet)
      std::fprintf(stderr, "seatfe solve: %s: %zu nodes, %zu elements, quasi-static, %d steps\n",
                   sa.deck.c_str(), model.num_nodes(), model.num_elements(), qo.initial_steps);
    linear_solver = solve::linear_solver_name(solver.linear_solver());
    linear_choice = solver.linear_solver_choice();
    if (!sa.quiet && !linear_choice.empty())
      std::fprintf(stderr, "seatfe solve: linear solver %s\n", linear_choice.c_str());
    const solve::RunResult r = run(solver, sink);
    return report(r, solver, sink, std::vector<double>(solver.displacement().size(), 0.0));
  }

  /// explicit dynamics to the deck's end time (EX-1)
  int explicit_solve() {
    solve::ExplicitOptions eo;
    eo.threads = sa.threads;
    eo.max_cycles = model.controls.end_cycles;
    solve::ExplicitSolver solver(model, eo);
    Sink<solve::ExplicitSolver> sink(model, solver, out_dir, name, sa.vtu, tp);
    sink.set_encoding(sa.vtu_format);
    if (!sa.quiet)
      std::fprintf(stderr,
                   "seatfe solve: %s: %zu nodes, %zu elements, explicit, stable dt %.4g s\n",
                   sa.deck.c_str(), model.num_nodes(), model.num_elements(),
                   model.controls.tssfac * solver.stable_dt());
    const solve::RunResult r = run(solver, sink);
    return report(r, solver, sink, solver.velocity());
  }
};

}  // namespace

int solve_command(const std::vector<std::string>& args) {
  SolveArgs sa;
  if (const int code = parse_solve_args(args, sa); code >= 0) return code;
  if (sa.keywords) {
    print_keyword_table();
    return kOk;
  }
  sa.vtu_format = vtu_encoding(sa.vtu_text);
  if (sa.deck.empty()) {
    std::fprintf(stderr, "seatfe solve: no deck given (seatfe solve --help)\n");
    return kUsage;
  }
  if (const std::string why = reach_lcm_url(sa.lcm.url); !why.empty()) {  // before any work
    std::fprintf(stderr, "seatfe solve: output error: %s\n", why.c_str());
    return kOutputError;
  }
  const auto wall0 = std::chrono::steady_clock::now();
  Model model;
  std::vector<contact::InitialPenetration> pushed;
  if (const int code = read_deck(sa, model, pushed); code >= 0) return code;
  const std::string name = fs::path(sa.deck).stem().string();
  const fs::path out_dir =
      sa.out.empty() ? fs::path(sa.deck).parent_path() / (name + "_out") : fs::path(sa.out);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "seatfe solve: cannot create output folder %s: %s\n",
                 out_dir.string().c_str(), ec.message().c_str());
    return kOutputError;
  }
  if (sa.threads > 0) omp_set_num_threads(sa.threads);
  TerminalProgress tp(sa.quiet);
  tp.set_log_level(solve::parse_log_level(sa.log_text));
  if (sa.force_qs && sa.force_ex) {
    std::fprintf(stderr, "seatfe solve: --quasi-static and --explicit exclude each other\n");
    return kUsage;
  }
  if (sa.iterative && sa.direct) {
    std::fprintf(stderr, "seatfe solve: --iterative and --direct exclude each other\n");
    return kUsage;
  }
  const bool quasi_static = sa.force_qs || (model.controls.implicit && !sa.force_ex);
  DeckRun dr{sa, model, std::move(pushed), name, out_dir, quasi_static, wall0, tp, {}, {}};
  try {
    return dr.quasi_static ? dr.quasi_static_solve() : dr.explicit_solve();
  } catch (const InputError& e) {
    tp.finish();
    std::fprintf(stderr, "seatfe solve: %s: %s\n",
                 e.where().empty() ? "model error" : "output error", e.what());
    return e.where().empty() ? kInputError : kOutputError;
  }
}

}  // namespace seatfe::cli
