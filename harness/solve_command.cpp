// seatfe solve DECK: read a keyword deck, run it, write VTU/PVD and a JSON summary.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/element/solid_block.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/vtu_writer.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "summary.hpp"
#include "terminal_progress.hpp"

namespace seatfe::cli {

namespace fs = std::filesystem;

namespace {

void help() {
  std::printf(
      "usage: seatfe solve DECK [options]\n\n"
      "Runs an LS-DYNA keyword deck with the explicit solver (dynamic relaxation first when the\n"
      "deck asks for it) and writes, in the output folder:\n"
      "  NAME.pvd + NAME_NNNN.vtu   states for ParaView (displacement, velocity, stress)\n"
      "  summary.json               final time, energies, reaction forces per set, wall time\n\n"
      "options:\n"
      "  --out DIR             output folder (default: NAME_out beside the deck)\n"
      "  --skip-unsupported    skip keywords seatfe does not support (each is listed)\n"
      "  --threads N           OpenMP threads (default: all cores)\n"
      "  --no-vtu              write only the summary\n"
      "  --quiet               no progress on the terminal\n"
      "  --help                this text\n\n"
      "exit codes: 0 ok, 1 usage, 2 input error, 3 solver failure (the last good state is\n"
      "written), 4 output error\n");
}

class Sink : public solve::Observer {
 public:
  Sink(const Model& m, const solve::ExplicitSolver& s, fs::path out, std::string name, bool vtu,
       TerminalProgress& tp)
      : model_(m), solver_(s), out_(std::move(out)), name_(std::move(name)), vtu_(vtu),
        pvd_((out_ / (name_ + ".pvd")).string()), tp_(tp) {}
  void progress(const solve::Progress& p) override { tp_.report(p); }
  void output(const solve::StateView& sv) override { write_state(sv.time, *sv.u, *sv.v); }

  void write_state(double time, const std::vector<double>& u, const std::vector<double>& v) {
    if (!vtu_) return;
    std::vector<double> x(u.size()), stress;
    for (std::size_t i = 0; i < model_.num_nodes(); ++i)
      for (int k = 0; k < 3; ++k) x[3 * i + k] = model_.coords[i][k] + u[3 * i + k];
    for (std::size_t b = 0; b < solver_.blocks().size(); ++b) {
      const auto& blk = solver_.blocks()[b];
      for (std::size_t e = 0; e < blk.size(); ++e) {
        double s6[6];
        element::element_cauchy(blk, e, x.data(), solver_.history(b).data(), s6);
        stress.insert(stress.end(), s6, s6 + 6);
      }
    }
    char name[64];
    std::snprintf(name, sizeof name, "_%04zu.vtu", pvd_.size());
    const std::string file = name_ + name;
    io::write_vtu((out_ / file).string(), model_, {&u, &v, &stress});
    pvd_.add(time, file);
    pvd_.write();
  }

 private:
  const Model& model_;
  const solve::ExplicitSolver& solver_;
  fs::path out_;
  std::string name_;
  bool vtu_;
  io::PvdWriter pvd_;
  TerminalProgress& tp_;
};

}  // namespace

int solve_command(const std::vector<std::string>& args) {
  std::string deck, out;
  io::ReadOptions ro;
  int threads = 0;
  bool quiet = false, vtu = true;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](const char* what) -> std::string {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs " + what);
      return args[++i];
    };
    try {
      if (a == "--help" || a == "-h") {
        help();
        return kOk;
      } else if (a == "--out") {
        out = next("a folder");
      } else if (a == "--skip-unsupported") {
        ro.skip_unsupported = true;
      } else if (a == "--threads") {
        threads = std::stoi(next("a number"));
        if (threads < 1) throw std::invalid_argument("--threads needs a positive number");
      } else if (a == "--quiet") {
        quiet = true;
      } else if (a == "--no-vtu") {
        vtu = false;
      } else if (!a.empty() && a[0] == '-') {
        throw std::invalid_argument("unknown option " + a);
      } else if (deck.empty()) {
        deck = a;
      } else {
        throw std::invalid_argument("only one deck can be given (got '" + deck + "' and '" + a + "')");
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
  const auto wall0 = std::chrono::steady_clock::now();
  Model model;
  try {
    model = io::read_keyword_file(deck, ro);
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe solve: input error: %s\n", e.what());
    return kInputError;
  }
  for (const auto& s : model.skipped)
    std::fprintf(stderr, "seatfe solve: skipped unsupported keyword *%s at %s\n",
                 s.keyword.c_str(), s.where.c_str());
  const std::string name = fs::path(deck).stem().string();
  const fs::path out_dir = out.empty() ? fs::path(deck).parent_path() / (name + "_out") : fs::path(out);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "seatfe solve: cannot create output folder %s: %s\n",
                 out_dir.string().c_str(), ec.message().c_str());
    return kOutputError;
  }
  if (threads > 0) omp_set_num_threads(threads);
  TerminalProgress tp(quiet);
  try {
    solve::ExplicitOptions eo;
    eo.threads = threads;
    eo.max_cycles = model.controls.end_cycles;
    solve::ExplicitSolver solver(model, eo);
    Sink sink(model, solver, out_dir, name, vtu, tp);
    if (!quiet)
      std::fprintf(stderr, "seatfe solve: %s: %zu nodes, %zu elements, stable dt %.4g s\n",
                   deck.c_str(), model.num_nodes(), model.num_elements(),
                   model.controls.tssfac * solver.stable_dt());
    solve::RunResult r = solver.run(&sink);
    tp.finish();
    SummaryInfo info{deck, r.ok ? "ok" : "failed", r.error, 0.0, omp_get_max_threads()};
    info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!r.ok) sink.write_state(r.time, solver.displacement(), solver.velocity());
    write_summary((out_dir / "summary.json").string(), model, r, info);
    std::printf("seatfe solve: %s\n", r.ok ? "finished" : "FAILED");
    if (!r.ok) std::printf("  error           %s\n  last good state written (time %.6g)\n",
                           r.error.c_str(), r.time);
    std::printf("  final time      %.6g s in %ld cycles (last dt %.4g s)\n", r.time, r.cycles, r.dt);
    if (model.controls.dynamic_relaxation)
      std::printf("  dyn. relaxation %s after %ld cycles\n",
                  r.dr_converged ? "converged" : "NOT converged", r.dr_cycles);
    std::printf("  energy          kinetic %.6g  internal %.6g  external work %.6g  damping %.6g"
                "  (balance error %.3g)\n",
                r.energy.kinetic, r.energy.internal, r.energy.external_work, r.energy.damping,
                r.energy.balance_error);
    for (const auto& rr : r.reactions)
      std::printf("  reaction        %s set %lld: (%.6g, %.6g, %.6g) N\n", rr.kind.c_str(),
                  static_cast<long long>(rr.set_id), rr.force.x(), rr.force.y(), rr.force.z());
    std::printf("  wall time       %.3f s on %d thread(s)\n  output          %s\n", info.wall_s,
                info.threads, out_dir.string().c_str());
    return r.ok ? kOk : kSolverFailure;
  } catch (const InputError& e) {
    tp.finish();
    std::fprintf(stderr, "seatfe solve: %s: %s\n",
                 e.where().empty() ? "model error" : "output error", e.what());
    return e.where().empty() ? kInputError : kOutputError;
  }
}

}  // namespace seatfe::cli
