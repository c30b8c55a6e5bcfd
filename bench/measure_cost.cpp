// bench_measure: the cost of one seat frame's measures (pressure maps of both 48 x 48 mats from
// the cushions' nodal forces, their metrics, the resultants) and of writing it as JSON: what a
// live publisher pays per output frame. Prints microseconds per frame and the machine.
#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>

#include "machine.hpp"
#include "seatfe/contact/surface.hpp"
#include "seatfe/generate/seat.hpp"
#include "seatfe/io/foam_curve_file.hpp"
#include "seatfe/io/frame_json.hpp"
#include "seatfe/measure/pressure_metrics.hpp"

using namespace seatfe;

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 200;
  generate::SeatSpec spec;
  Curve c;
  c.a = {0.1, 0.5};
  c.o = {0.002, 0.004};
  spec.seat_pan->foam.curve = c;
  spec.backrest->foam.curve = c;
  generate::Seat seat;
  const Model m = generate::build_seat_model(spec, &seat);
  std::vector<contact::Surface> surfaces;
  std::vector<contact::SurfaceLoad> loads;
  surfaces.reserve(2);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0.0, 0.5);  // N per node: about 1.5 kPa mean
  for (const auto& cu : seat.cushions)
    surfaces.push_back(
        contact::build_surface(m, {SurfaceRef::Kind::SegmentSet, cu.top_segment_set}, "top"));
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    contact::SurfaceLoad L;
    L.surface = &surfaces[k];
    L.node_force.resize(3 * surfaces[k].nodes.size());
    for (std::size_t i = 0; i < surfaces[k].nodes.size(); ++i)
      for (int d = 0; d < 3; ++d) L.node_force[3 * i + d] = -U(rng) * seat.cushions[k].normal[d];
    loads.push_back(std::move(L));
  }
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r)
    for (std::size_t k = 0; k < loads.size(); ++k) {
      const auto map = measure::pressure_map(seat.cushions[k].mat, loads[k], m.coords);
      sink += measure::pressure_metrics(map).mp_kpa;
    }
  const auto t1 = std::chrono::steady_clock::now();
  measure::Frame f;
  for (std::size_t k = 0; k < loads.size(); ++k) {
    const auto map = measure::pressure_map(seat.cushions[k].mat, loads[k], m.coords);
    const std::string code = measure::support_code(seat.cushions[k].support);
    measure::add_pressure_metrics(f, code, measure::pressure_metrics(map));
    f.maps[code] = map;
  }
  std::size_t bytes = 0;
  for (int r = 0; r < reps; ++r) {
    std::ostringstream out;
    io::write_frame_json(f, out);
    bytes = out.str().size();
  }
  const auto t2 = std::chrono::steady_clock::now();
  const double us_maps = std::chrono::duration<double, std::micro>(t1 - t0).count() / reps;
  const double us_json = std::chrono::duration<double, std::micro>(t2 - t1).count() / reps;
  std::printf("bench_measure on %s, %d frames (checksum %.3g)\n", bench::cpu_name().c_str(), reps,
              sink);
  std::printf("  two 48 x 48 maps + metrics from %zu + %zu surface nodes: %.0f us per frame\n",
              surfaces[0].nodes.size(), surfaces[1].nodes.size(), us_maps);
  std::printf("  frame as JSON (%zu bytes, both maps): %.0f us per frame\n", bytes, us_json);
  return 0;
}
