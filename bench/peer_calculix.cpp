// Peer benchmark (issue: quasi-static at least 10x faster than CalculiX on the same deck).
// A Neo-Hookean block 100 x 100 x 50 mm, C10 = 0.0005 MPa, D1 = 4 (K = 0.5 MPa), bottom held in
// z (one bottom corner also in x and y, the next corner along x also in y), top displaced
// -20 mm, nonlinear geometry, 10 increments. The program writes the mesh as a CalculiX deck and
// as a seatfe (LS-DYNA keyword) deck, runs both on this machine, checks the top reactions agree
// within 1 % (closed form -21.766 N), and prints the wall-time ratio; then seatfe alone on 2x,
// 4x and 8x the element count, with the exponent of time against unknowns.
// Usage: bench_peer_calculix [--no-ccx] [--ccx-levels N] [--levels N (1-5, default 4)]
// [--first N] [--iterative | --direct] [--one-path]
// (default: the solver's automatic choice, QS-3h, and beside it the multigrid-preconditioned
// GMRES on every mesh; --iterative: the multigrid alone, --direct the factorisation and the
// multigrid; --one-path: no second run; CalculiX from the calculix-ccx package)
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "peer_block.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/keyword_writer.hpp"
#include "seatfe/mesh/box_mesh.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"

using namespace seatfe;
using bench::block_model;
using bench::Level;
namespace fs = std::filesystem;

namespace {
void write_ccx(const Model& m, const BoxGrid& g, const std::string& path) {
  std::ofstream f(path);
  f.precision(12);
  f << "*HEADING\n" << m.title << "\n*NODE\n";
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    f << m.node_ids[i] << ", " << m.coords[i].x() << ", " << m.coords[i].y() << ", "
      << m.coords[i].z() << "\n";
  f << "*ELEMENT, TYPE=C3D8, ELSET=EALL\n";
  const auto& b = m.blocks[0];
  for (std::size_t e = 0; e < b.size(); ++e) {
    f << b.element_ids[e];
    for (int q = 0; q < 8; ++q) f << ", " << m.node_ids[b.connectivity[e * 8 + q]];
    f << "\n";
  }
  auto nset = [&](const char* name, const std::vector<int>& nodes) {
    f << "*NSET, NSET=" << name << "\n";
    for (std::size_t k = 0; k < nodes.size(); ++k)
      f << m.node_ids[nodes[k]] << ((k % 10 == 9 || k + 1 == nodes.size()) ? "\n" : ", ");
  };
  nset("BOTTOM", g.face(2, 0));
  nset("TOP", g.face(2, 1));
  nset("C1", {g.node(0, 0, 0)});
  nset("C2", {g.node(1, 0, 0)});
  f << "*MATERIAL, NAME=NH\n*HYPERELASTIC, NEO HOOKE\n0.0005, 4.0\n"
    << "*SOLID SECTION, ELSET=EALL, MATERIAL=NH\n"
    << "*BOUNDARY\nBOTTOM, 3, 3, 0.\nC1, 1, 2, 0.\nC2, 2, 2, 0.\n"
    << "*STEP, NLGEOM, INC=1000\n*STATIC, DIRECT\n0.1, 1.0\n*BOUNDARY\nTOP, 3, 3, -20.\n"
    << "*NODE PRINT, NSET=TOP, TOTALS=ONLY\nRF\n*END STEP\n";
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The last "total force" line of a CalculiX .dat file: fz.
double ccx_reaction(const std::string& dat) {
  std::ifstream f(dat);
  std::string line;
  double fz = NAN;
  bool next = false;
  while (std::getline(f, line)) {
    if (line.find("total force") != std::string::npos) {
      next = true;
      continue;
    }
    if (next && line.find_first_not_of(' ') != std::string::npos) {
      std::istringstream s(line);
      double fx, fy;
      s >> fx >> fy >> fz;
      next = false;
    }
  }
  return fz;
}

struct SeatfeRun {
  double wall, reaction;
  int unknowns, iterations;
  std::string solver;  // the linear solver used ("direct" or "multigrid")
};

SeatfeRun run_seatfe(const std::string& deck, solve::LinearSolverKind kind) {
  const double t0 = now();
  const Model m = io::read_keyword_file(deck);
  const double t_read = now();
  solve::QuasiStaticOptions o;
  o.initial_steps = 10;
  o.linear_solver = kind;
  solve::QuasiStaticSolver s(m, o);
  if (!s.linear_solver_choice().empty())
    std::fprintf(stderr, "seatfe: linear solver %s\n", s.linear_solver_choice().c_str());
  const double t_setup = now();
  const auto r = s.run();
  const double wall = now() - t0;
  std::fprintf(stderr, "seatfe: read the deck %.3f s, set up %.3f s, solve %.3f s\n", t_read - t0,
               t_setup - t_read, now() - t_setup);
  if (!r.ok) std::fprintf(stderr, "seatfe failed: %s\n", r.error.c_str());
  int its = 0;
  for (const auto& st : s.steps()) its += st.iterations;
  return {wall, r.reactions.back().force.z(), static_cast<int>(3 * m.num_nodes()), its,
          solve::linear_solver_name(s.linear_solver())};
}
}  // namespace

int main(int argc, char** argv) {
  bool ccx = true;
  // the default: the direct solver unless the factor's predicted cost is past the multigrid's
  // crossover (QS-3h)
  solve::LinearSolverKind kind = solve::LinearSolverKind::Automatic;
  // and the multigrid on every mesh where the path taken is the factorisation, for the time's
  // growth on the path meant for large models (QS-3g); --one-path: only the one
  bool also_multigrid = true;
  int ccx_levels = 1;
  std::size_t max_levels = 4, first_level = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-ccx")
      ccx = false;
    else if (a == "--iterative")  // the multigrid-preconditioned GMRES (QS-3g)
      kind = solve::LinearSolverKind::Iterative;
    else if (a == "--direct")  // the factorisation on every mesh
      kind = solve::LinearSolverKind::Direct;
    else if (a == "--one-path")
      also_multigrid = false;
    else if (a == "--ccx-levels" && i + 1 < argc)
      ccx_levels = std::atoi(argv[++i]);
    else if (a == "--levels" && i + 1 < argc)
      max_levels = static_cast<std::size_t>(std::atoi(argv[++i]));
    else if (a == "--first" && i + 1 < argc)
      first_level = static_cast<std::size_t>(std::atoi(argv[++i]));
  }
  if (ccx && std::system("command -v ccx > /dev/null 2>&1") != 0) {
    std::fprintf(stderr, "ccx not found (apt-get install calculix-ccx); running seatfe only\n");
    ccx = false;
  }
  const fs::path dir = fs::temp_directory_path() / "seatfe_peer_bench";
  fs::create_directories(dir);
  utsname u;
  uname(&u);
  std::printf("peer benchmark: Neo-Hookean block, 40 %% compression, 10 increments (%s %s)\n",
              u.sysname, u.release);
  std::printf("closed form top reaction: -21.766 N (docs/reference/peers.md)\n\n");
  std::printf("%-10s %8s %9s %12s %12s %9s %10s %10s %8s  %-13s %12s\n", "mesh", "elements",
              "unknowns", "seatfe Fz", "ccx Fz", "diff %", "seatfe s", "ccx s", "ratio",
              "linear solver", "multigrid s");
  // the four meshes (1x, 2x, 4x, 8x the elements), and with --levels 5 a fifth at 16x
  // (past the direct and multigrid paths' crossover, QS-3g)
  std::vector<Level> levels = {
      {24, 24, 12}, {30, 30, 15}, {38, 38, 19}, {48, 48, 24}, {60, 60, 30}};
  levels.resize(std::clamp<std::size_t>(max_levels, 1, levels.size()));
  std::vector<double> logn, logt, logt_mg;
  for (std::size_t k = std::max<std::size_t>(first_level, 1) - 1; k < levels.size(); ++k) {
    const Level& L = levels[k];
    BoxGrid g;
    const Model m = block_model(L, g);
    char name[64];
    std::snprintf(name, sizeof name, "block_%dx%dx%d", L.nx, L.ny, L.nz);
    const std::string deck = (dir / (std::string(name) + ".k")).string();
    io::write_keyword_file(m, deck);
    const SeatfeRun sr = run_seatfe(deck, kind);
    SeatfeRun mg = sr;
    if (also_multigrid && sr.solver != "multigrid")
      mg = run_seatfe(deck, solve::LinearSolverKind::Iterative);
    double cfz = NAN, cwall = NAN;
    if (ccx && static_cast<int>(k) < ccx_levels) {
      write_ccx(m, g, (dir / (std::string(name) + ".inp")).string());
      const double t0 = now();
      const std::string cmd = "cd " + dir.string() + " && OMP_NUM_THREADS=2 ccx -i " + name +
                              " > " + name + ".ccxlog 2>&1";
      if (std::system(cmd.c_str()) == 0) {
        cwall = now() - t0;
        cfz = ccx_reaction((dir / (std::string(name) + ".dat")).string());
      }
    }
    std::printf(
        "%-10s %8zu %9d %12.4f %12.4f %9.3f %10.3f %10.3f %8.1f  %-13s %12.3f\n",
        (std::to_string(L.nx) + "x" + std::to_string(L.ny) + "x" + std::to_string(L.nz)).c_str(),
        m.num_elements(), sr.unknowns, sr.reaction, cfz,
        100.0 * (sr.reaction - cfz) / std::abs(cfz), sr.wall, cwall, cwall / sr.wall,
        sr.solver.c_str(), also_multigrid || sr.solver == "multigrid" ? mg.wall : NAN);
    if (mg.solver == "multigrid" &&
        std::abs(mg.reaction - sr.reaction) > 1e-3 * std::abs(sr.reaction))
      std::printf("  (the multigrid's top reaction %.4f N)\n", mg.reaction);
    std::fflush(stdout);
    logn.push_back(std::log(sr.unknowns));
    logt.push_back(std::log(sr.wall));
    logt_mg.push_back(std::log(mg.wall));
  }
  // least-squares slope of log time against log unknowns
  auto slope = [&](const std::vector<double>& lt) {
    double mn = 0, mt = 0;
    for (std::size_t i = 0; i < logn.size(); ++i) {
      mn += logn[i] / logn.size();
      mt += lt[i] / lt.size();
    }
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < logn.size(); ++i) {
      sxy += (logn[i] - mn) * (lt[i] - mt);
      sxx += (logn[i] - mn) * (logn[i] - mn);
    }
    return sxy / sxx;
  };
  if (logn.size() < 2) {
    std::printf("\none mesh: no exponent (--levels 2 or more for how time grows)\n");
  } else {
    std::printf("\nseatfe time grows as unknowns^%.2f (goal <= 1.3) on the path taken\n",
                slope(logt));
    if (also_multigrid && logt_mg != logt)
      std::printf("and as unknowns^%.2f on the multigrid path (QS-3g)\n", slope(logt_mg));
  }
  return 0;
}
