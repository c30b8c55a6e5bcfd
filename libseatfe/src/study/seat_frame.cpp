// A seat's measured frame (docs/theory/measures.md, MS-2..6).
#include "seatfe/study/seat_frame.hpp"

#include <stdexcept>

namespace seatfe::study {

measure::Frame seat_frame(const SeatFrameInput& in) {
  if (!in.seat || !in.links || !in.contact || !in.coords)
    throw std::invalid_argument("seat_frame: seat, links, contact and coords are required");
  measure::Frame f;
  f.configuration = in.configuration;
  f.source = measure::Source::Simulation;
  f.trial_id = in.trial_id;
  f.time = in.time;
  f.spa_deg = in.seat->spec.spa_deg;
  f.sp2ba_deg = in.seat->spec.sp2ba_deg;
  f.threshold_kpa = in.threshold_kpa;
  f.forces =
      measure::seat_forces(in.contact->results(), *in.links, in.seat->tilts(), in.body_weight_n);
  const auto loads = in.contact->surface_loads();
  for (const auto& link : *in.links) {
    if (link.kind != "contact") continue;
    const generate::Cushion* c = in.seat->find(link.support);
    if (!c) continue;
    const std::string side = link.support_is_master ? "master" : "slave";
    for (const auto& L : loads) {
      if (L.interface_id != link.id || L.side != side) continue;
      const std::string code = measure::support_code(link.support);
      measure::PressureMap map = measure::pressure_map(c->mat, L, *in.coords);
      measure::add_pressure_metrics(f, code, measure::pressure_metrics(map, in.threshold_kpa));
      f.maps[code] = std::move(map);
    }
  }
  return f;
}

}  // namespace seatfe::study
