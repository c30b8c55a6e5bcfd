#pragma once
// An observer that writes the states a solver hands over (VTU + PVD: displacement, velocity,
// stress, contact force and pressure) and shows its progress. Shared by solve and run.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "seatfe/element/solid_block.hpp"
#include "seatfe/io/vtu_writer.hpp"
#include "seatfe/solve/observer.hpp"
#include "terminal_progress.hpp"

namespace seatfe::cli {

// Writes the states a solver hands over (VTU + PVD) and shows its progress.
template <class Solver>
class Sink : public solve::Observer {
 public:
  Sink(const Model& m, const Solver& s, std::filesystem::path out, std::string name, bool vtu,
       TerminalProgress& tp)
      : model_(m),
        solver_(s),
        out_(std::move(out)),
        name_(std::move(name)),
        vtu_(vtu),
        pvd_((out_ / (name_ + ".pvd")).string()),
        tp_(tp) {}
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
    // contact: nodal forces summed over interfaces, the largest pressure at each node
    std::vector<double> cf, cp;
    if (const auto* cs = solver_.contact()) {
      cf.assign(3 * model_.num_nodes(), 0.0);
      cp.assign(model_.num_nodes(), 0.0);
      for (const auto& L : cs->surface_loads())
        for (std::size_t i = 0; i < L.surface->nodes.size(); ++i) {
          const auto n = static_cast<std::size_t>(L.surface->nodes[i]);
          for (int k = 0; k < 3; ++k) cf[3 * n + k] += L.node_force[3 * i + k];
          cp[n] = std::max(cp[n], L.node_pressure[i]);
        }
    }
    char name[64];
    std::snprintf(name, sizeof name, "_%04zu.vtu", pvd_.size());
    const std::string file = name_ + name;
    io::write_vtu((out_ / file).string(), model_,
                  {&u, &v, &stress, cf.empty() ? nullptr : &cf, cp.empty() ? nullptr : &cp});
    pvd_.add(time, file);
    pvd_.write();
  }

 private:
  const Model& model_;
  const Solver& solver_;
  std::filesystem::path out_;
  std::string name_;
  bool vtu_;
  io::PvdWriter pvd_;
  TerminalProgress& tp_;
};

}  // namespace seatfe::cli
