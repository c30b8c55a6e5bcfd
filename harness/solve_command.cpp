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

#include "args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "lcm_publisher.hpp"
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

void help() {
  std::printf(
      "usage: seatfe solve DECK [options]\n\n"
      "Runs an LS-DYNA keyword deck with the explicit solver (dynamic relaxation first when the\n"
      "deck asks for it), or quasi-statically (Newton, KINSOL) when the deck has\n"
      "*CONTROL_IMPLICIT_GENERAL with IMFLAG 1 or --quasi-static is given, and writes, in the\n"
      "output folder:\n"
      "  NAME.pvd + NAME_NNNN.vtu   states for ParaView (displacement, velocity, stress)\n"
      "  summary.json               final time, energies, reaction forces per set, wall time\n\n"
      "options:\n"
      "  --out DIR             output folder (default: NAME_out beside the deck)\n"
      "  --skip-unsupported    skip keywords seatfe does not support (each is listed)\n"
      "  --keywords            the table of supported keywords and the cards read (Markdown)\n"
      "  --units SYSTEM        the deck's units, converted on reading: mm-s-t-N (seatfe's own,\n"
      "                        the default), mm-ms-kg-kN, mm-ms-g-N, mm-s-kg-mN, m-s-kg-N,\n"
      "                        cm-s-g-dyn, in-s-lbfs2/in-lbf; outputs are in mm, s, t, N, MPa\n"
      "  --threads N           OpenMP threads (default: all cores)\n"
      "  --quasi-static        solve for static equilibrium (load steps, Newton)\n"
      "  --explicit            explicit dynamics even if the deck asks for implicit\n"
      "  --steps N             quasi-static: initial number of load steps (default: ENDTIM/DT0\n"
      "                        or 10)\n"
      "  --iterative           quasi-static: GMRES with a smoothed-aggregation multigrid\n"
      "                        preconditioner instead of the sparse Cholesky (for models too\n"
      "                        large to factorise)\n"
      "  --direct              quasi-static: the sparse Cholesky whatever the model's size\n"
      "                        (default: the Cholesky unless its predicted cost or memory is\n"
      "                        past the multigrid's crossover; the choice is reported)\n"
      "  --no-vtu              write only the summary\n"
      "  --vtu-format F        binary (appended, the default), zlib (appended, compressed)\n"
      "                        or ascii\n"
      "  --lcm URL             publish solver status and support forces live over LCM\n"
      "                        (loopback only: memq://, file://LOG?mode=w, tcpq://127.0.0.1:PORT)\n"
      "  --log LEVEL           the solvers' diagnostics on stderr: quiet (default), info,\n"
      "                        stats (linear algebra costs), debug, trace (KINSOL's lines)\n"
      "  --lcm-rate HZ         status messages per second at most (default 10)\n"
      "  --lcm-log FILE        the same messages into an LCM log (as lcm-logger writes it),\n"
      "                        with --lcm or alone\n"
      "  --config NAME         configuration name in the messages (default: the deck's name)\n"
      "  --trial ID            trial id in the messages (default: run)\n"
      "  --quiet               no progress on the terminal\n"
      "  --help                this text\n\n"
      "exit codes: 0 ok, 1 usage, 2 input error, 3 solver failure (the last good state is\n"
      "written), 4 output error\n\n"
      "keywords read (--keywords: the cards of each; _TITLE where the manual has it):\n");
  // the reader's registry, wrapped at 92 columns
  std::string line = " ";
  for (const char* const* k = io::supported_keywords(); *k; ++k) {
    if (line.size() + std::strlen(*k) + 1 > 92) {
      std::printf("%s\n", line.c_str());
      line = " ";
    }
    line += std::string(" ") + *k;
  }
  std::printf("%s\n", line.c_str());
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

int solve_command(const std::vector<std::string>& args) {
  std::string deck, out;
  io::ReadOptions ro;
  int threads = 0;
  io::VtuEncoding vtu_format = io::VtuEncoding::Binary;
  bool quiet = false, vtu = true, force_qs = false, force_ex = false, iterative = false,
       direct = false;
  int steps = 0;
  std::string lcm_url, lcm_log, lcm_config, lcm_trial = "run";
  double lcm_rate = 10.0;
  solve::LogLevel log_level = solve::LogLevel::Quiet;  // --log
  for (Args in(args); in.more();) {
    const std::string& a = in.take();
    try {
      if (a == "--help" || a == "-h") {
        help();
        return kOk;
      } else if (a == "--keywords") {
        print_keyword_table();
        return kOk;
      } else if (a == "--out") {
        out = in.value("a folder");
      } else if (a == "--skip-unsupported") {
        ro.skip_unsupported = true;
      } else if (a == "--units") {
        ro.units = in.value("a unit system");
        io::unit_system(ro.units);  // known, or the list of known ones
      } else if (a == "--threads") {
        threads = static_cast<int>(in.integer("a number", 1, 4096));
        if (threads < 1) throw std::invalid_argument("--threads needs a positive number");
      } else if (a == "--quiet") {
        quiet = true;
      } else if (a == "--quasi-static") {
        force_qs = true;
      } else if (a == "--explicit") {
        force_ex = true;
      } else if (a == "--iterative") {
        iterative = true;
      } else if (a == "--direct") {
        direct = true;
      } else if (a == "--steps") {
        steps = static_cast<int>(in.integer("a number", 1, 100000000));
        if (steps < 1) throw std::invalid_argument("--steps needs a positive number");
      } else if (a == "--log") {
        log_level = solve::parse_log_level(in.value("a log level"));
      } else if (take_lcm_option(a, in, lcm_url, lcm_rate, lcm_log)) {
      } else if (a == "--config") {
        lcm_config = in.value("a name");
      } else if (a == "--trial") {
        lcm_trial = in.value("an id");
      } else if (a == "--no-vtu") {
        vtu = false;
      } else if (a == "--vtu-format") {
        vtu_format = vtu_encoding(in.value("ascii, binary or zlib"));
      } else if (!a.empty() && a[0] == '-') {
        throw std::invalid_argument("unknown option " + a);
      } else if (deck.empty()) {
        deck = a;
      } else {
        throw std::invalid_argument("only one deck can be given (got '" + deck + "' and '" + a +
                                    "')");
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "seatfe solve: %s (seatfe solve --help)\n", e.what());
      return kUsage;
    }
  }
  if (deck.empty()) {
    std::fprintf(stderr, "seatfe solve: no deck given (seatfe solve --help)\n");
    return kUsage;
  }
  if (const std::string why = reach_lcm_url(lcm_url); !why.empty()) {  // before any work
    std::fprintf(stderr, "seatfe solve: output error: %s\n", why.c_str());
    return kOutputError;
  }
  const auto wall0 = std::chrono::steady_clock::now();
  Model model;
  std::vector<SkippedKeyword> skipped;  // listed even when a later card stops the read
  ro.skipped = &skipped;
  try {
    model = io::read_keyword_file(deck, ro);
  } catch (const InputError& e) {
    print_skipped("seatfe solve", skipped);
    std::fprintf(stderr, "seatfe solve: input error: %s\n", e.what());
    return kInputError;
  }
  print_skipped("seatfe solve", model.skipped);
  // initial penetrations of interfaces with IGNORE = 0: slave nodes moved onto the surface
  std::vector<contact::InitialPenetration> pushed;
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
  const std::string name = fs::path(deck).stem().string();
  const fs::path out_dir =
      out.empty() ? fs::path(deck).parent_path() / (name + "_out") : fs::path(out);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "seatfe solve: cannot create output folder %s: %s\n",
                 out_dir.string().c_str(), ec.message().c_str());
    return kOutputError;
  }
  if (threads > 0) omp_set_num_threads(threads);
  TerminalProgress tp(quiet);
  tp.set_log_level(log_level);
  if (force_qs && force_ex) {
    std::fprintf(stderr, "seatfe solve: --quasi-static and --explicit exclude each other\n");
    return kUsage;
  }
  if (iterative && direct) {
    std::fprintf(stderr, "seatfe solve: --iterative and --direct exclude each other\n");
    return kUsage;
  }
  const bool quasi_static = force_qs || (model.controls.implicit && !force_ex);
  const long eo_max_dr = solve::ExplicitOptions{}.max_dr_cycles;
  try {
    solve::RunResult r;
    std::vector<double> u_final, v_final;
    std::string linear_solver, linear_choice;  // quasi-static: the solver and why (QS-3h)
    // the live publisher, when asked for, beside the VTU sink
    auto run_with_lcm = [&](auto& solver, auto& sink) {
      if (lcm_url.empty() && lcm_log.empty()) return solver.run(&sink);
      LcmPublisher pub(
          lcm_url, lcm_config.empty() ? name : lcm_config, lcm_trial, lcm_rate,
          model.controls.end_time,
          [&solver] {
            return solver.contact() ? solver.contact()->results()
                                    : std::vector<contact::InterfaceResult>{};
          },
          lcm_log);
      TeeObserver tee({&sink, &pub});
      solve::RunResult rr = solver.run(&tee);
      pub.finish(solve::Progress{quasi_static ? "quasi-static" : "transient", rr.time,
                                 model.controls.end_time, rr.cycles, rr.dt, rr.energy, 0.0},
                 rr.ok);
      std::fprintf(stderr, "seatfe solve: published %ld status and %ld force messages on %s\n",
                   pub.status_sent(), pub.forces_sent(),
                   (lcm_url + (lcm_url.empty() || lcm_log.empty() ? "" : " and ") +
                    (lcm_log.empty() ? "" : "the log " + lcm_log))
                       .c_str());
      if (pub.not_sent() > 0)
        std::fprintf(stderr,
                     "seatfe solve: %ld of those messages could not be sent (the connection was "
                     "lost); the outputs are written\n",
                     pub.not_sent());
      return rr;
    };
    auto report = [&](auto& solver, auto& sink) {
      tp.finish();
      SummaryInfo info;
      info.deck = deck;
      info.units = std::string("mm, s, t, N, MPa") +
                   (ro.units.empty() || ro.units == "mm-s-t-N"
                        ? ""
                        : " (the deck in " + ro.units + ", converted on reading)");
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
        if (!r.dr_converged && r.dr_cycles >= eo_max_dr)
          std::fprintf(stderr,
                       "seatfe solve: dynamic relaxation stopped unconverged at its bound of %ld "
                       "cycles (DRTERM not reached; loosen DRTOL or set DRTERM)\n",
                       eo_max_dr);
      }
      std::printf("  energy          kinetic %.6g  internal %.6g  external work %.6g  damping %.6g",
                  r.energy.kinetic, r.energy.internal, r.energy.external_work, r.energy.damping);
      if (std::isfinite(r.energy.balance_error))
        std::printf("  (balance error %.3g)\n", r.energy.balance_error);
      else
        std::printf("  (balance not computed in dynamic relaxation)\n");
      double umax = 0.0;
      const auto& u = solver.displacement();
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
      return r.ok ? kOk : kSolverFailure;
    };
    if (quasi_static) {
      solve::QuasiStaticOptions qo;
      qo.threads = threads;
      qo.linear_solver = iterative ? solve::LinearSolverKind::Iterative
                         : direct  ? solve::LinearSolverKind::Direct
                                   : solve::LinearSolverKind::Automatic;
      qo.initial_steps = steps > 0 ? steps : solve::initial_steps_of(model);
      solve::QuasiStaticSolver solver(model, qo);
      Sink<solve::QuasiStaticSolver> sink(model, solver, out_dir, name, vtu, tp);
      sink.set_encoding(vtu_format);
      if (!quiet)
        std::fprintf(stderr, "seatfe solve: %s: %zu nodes, %zu elements, quasi-static, %d steps\n",
                     deck.c_str(), model.num_nodes(), model.num_elements(), qo.initial_steps);
      linear_solver = solve::linear_solver_name(solver.linear_solver());
      linear_choice = solver.linear_solver_choice();
      if (!quiet && !linear_choice.empty())
        std::fprintf(stderr, "seatfe solve: linear solver %s\n", linear_choice.c_str());
      r = run_with_lcm(solver, sink);
      v_final.assign(solver.displacement().size(), 0.0);
      return report(solver, sink);
    }
    solve::ExplicitOptions eo;
    eo.threads = threads;
    eo.max_cycles = model.controls.end_cycles;
    solve::ExplicitSolver solver(model, eo);
    Sink<solve::ExplicitSolver> sink(model, solver, out_dir, name, vtu, tp);
    sink.set_encoding(vtu_format);
    if (!quiet)
      std::fprintf(stderr,
                   "seatfe solve: %s: %zu nodes, %zu elements, explicit, stable dt %.4g s\n",
                   deck.c_str(), model.num_nodes(), model.num_elements(),
                   model.controls.tssfac * solver.stable_dt());
    r = run_with_lcm(solver, sink);
    v_final = solver.velocity();
    return report(solver, sink);
  } catch (const InputError& e) {
    tp.finish();
    std::fprintf(stderr, "seatfe solve: %s: %s\n",
                 e.where().empty() ? "model error" : "output error", e.what());
    return e.where().empty() ? kInputError : kOutputError;
  }
}

}  // namespace seatfe::cli
