// Controls: termination, time step, damping, dynamic relaxation, the implicit switch, output
// interval and the contact controls.
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

void Reader::control_termination(Block& b) {
  need_cards(b, 1, "a card with ENDTIM");
  Card c(*b.cards[0], b.name, k8x10, {"ENDTIM", "ENDCYC", "DTMIN", "ENDENG", "ENDMAS"});
  unused_fields(c, {2, 3, 4}, "termination by time step, energy or mass is not supported");
  model.controls.end_time = c.real(0);
  model.controls.end_cycles = static_cast<long>(c.integer(1));
  if (model.controls.end_time < 0.0) c.fail(0, "must be >= 0");
}

void Reader::control_timestep(Block& b) {
  need_cards(b, 1, "a card with DTINIT TSSFAC");
  Card c(*b.cards[0], b.name, k8x10,
         {"DTINIT", "TSSFAC", "ISDO", "TSLIMT", "DT2MS", "LCTM", "ERODE", "MS1ST"});
  unused_fields(c, {2, 3, 6, 7}, "ISDO, TSLIMT, ERODE and MS1ST are not supported");
  model.controls.dt_init = c.real(0);
  model.controls.tssfac = c.real(1) == 0.0 ? 0.9 : c.real(1);
  if (model.controls.tssfac < 0.0 || model.controls.tssfac > 1.0) c.fail(1, "must be in (0, 1]");
  if (c.real(4) > 0.0)
    c.fail(4,
           "uniform mass scaling (DT2MS > 0) is not supported; a "
           "negative DT2MS scales only the elements below |DT2MS|");
  model.controls.dt2ms = c.real(4);
  if (c.integer(5) != 0) c.fail(5, "a time-step limit curve (LCTM) is not supported");
}

void Reader::damping_global(Block& b) {
  need_cards(b, 1, "a card with LCID VALDMP");
  Card c(*b.cards[0], b.name, k8x10, {"LCID", "VALDMP", "STX", "STY", "STZ", "SRX", "SRY", "SRZ"});
  model.controls.damping_curve = c.integer(0);
  model.controls.damping = c.real(1);
  if (model.controls.damping < 0.0) c.fail(1, "must be >= 0");
  for (int k = 2; k < 8; ++k)
    if (c.real(k) != 0.0) c.fail(k, "directional scale factors are not supported");
  damping_where = b.cards[0];
}

void Reader::control_dynamic_relaxation(Block& b) {
  need_cards(b, 1, "a card with NRCYCK DRTOL DRFCTR");
  Card c(*b.cards[0], b.name, k8x10,
         {"NRCYCK", "DRTOL", "DRFCTR", "DRTERM", "TSSFDR", "IRELAL", "EDTTL", "IDRFLG"});
  Controls& k = model.controls;
  k.dr_check_cycles = c.integer(0) == 0 ? 250 : static_cast<int>(c.integer(0));
  k.dr_tolerance = c.real(1) == 0.0 ? 1e-3 : c.real(1);
  k.dr_factor = c.real(2) == 0.0 ? 0.995 : c.real(2);
  k.dr_end_time = c.real(3) == 0.0 ? 1e28 : c.real(3);
  k.dr_tssfac = c.real(4);
  if (c.integer(5) != 0) c.fail(5, "IRELAL is not supported");
  if (k.dr_factor <= 0.0 || k.dr_factor > 1.0) c.fail(2, "DRFCTR must be in (0, 1]");
  if (k.dr_check_cycles < 0) c.fail(0, "must be > 0");
  const Id flag = c.integer(7);
  if (flag != 0 && flag != 1) c.fail(7, "IDRFLG must be 0 or 1 (other modes not supported)");
  k.dynamic_relaxation = flag == 1;
}

void Reader::control_implicit_general(Block& b) {
  need_cards(b, 1, "a card with IMFLAG DT0");
  Card c(*b.cards[0], b.name, k8x10,
         {"IMFLAG", "DT0", "IMFORM", "NSBS", "IGS", "CNSTN", "FORM", "ZERO_V"});
  const Id flag = c.integer(0);
  if (flag != 0 && flag != 1) c.fail(0, "IMFLAG must be 0 (explicit) or 1 (implicit)");
  model.controls.implicit = flag == 1;
  model.controls.implicit_dt0 = c.real(1);
  if (model.controls.implicit_dt0 < 0.0) c.fail(1, "DT0 must be >= 0");
}

void Reader::database_binary_d3plot(Block& b) {
  need_cards(b, 1, "a card with DT");
  Card c(*b.cards[0], b.name, k8x10, {"DT", "LCDT", "BEAM", "NPLTC", "PSETID"});
  model.controls.output_interval = c.real(0);
  if (c.real(0) < 0.0) c.fail(0, "must be >= 0");
}

void Reader::control_contact(Block& b) {
  need_cards(b, 1, "a card with SLSFAC");
  Card c(*b.cards[0], b.name, k8x10,
         {"SLSFAC", "RWPNAL", "ISLCHK", "SHLTHK", "PENOPT", "THKCHG", "ORIEN", "ENMASS"});
  const double f = c.real(0);
  if (f < 0.0) c.fail(0, "must be >= 0");
  model.controls.contact_slsfac = f == 0.0 ? 0.1 : f;
  model.controls.contact_rwpnal = c.real(1);  // blank: 0, the constraint method (CT-12)
}

void write_controls(const Model& m, std::ostream& out) {
  const Controls& c = m.controls;
  out << "*CONTROL_TERMINATION\n" << num(c.end_time) << "," << c.end_cycles << "\n";
  out << "*CONTROL_TIMESTEP\n" << num(c.dt_init) << "," << num(c.tssfac);
  if (c.dt2ms != 0.0) out << ",0,0," << num(c.dt2ms);
  out << "\n";
  if (c.damping != 0.0 || c.damping_curve != 0)
    out << "*DAMPING_GLOBAL\n" << id(c.damping_curve) << "," << num(c.damping) << "\n";
  if (c.dynamic_relaxation)
    out << "*CONTROL_DYNAMIC_RELAXATION\n"
        << c.dr_check_cycles << "," << num(c.dr_tolerance) << "," << num(c.dr_factor) << ","
        << num(c.dr_end_time) << "," << num(c.dr_tssfac) << ",0,0,1\n";
  if (c.implicit || c.implicit_dt0 != 0.0)
    out << "*CONTROL_IMPLICIT_GENERAL\n"
        << (c.implicit ? 1 : 0) << "," << num(c.implicit_dt0) << "\n";
  if (c.output_interval > 0.0) out << "*DATABASE_BINARY_D3PLOT\n" << num(c.output_interval) << "\n";
}

void write_control_contact(const Model& m, std::ostream& out) {
  const Controls& c = m.controls;
  if (c.contact_slsfac != 0.1 || c.contact_rwpnal != 0.0)
    out << "*CONTROL_CONTACT\n" << num(c.contact_slsfac) << "," << num(c.contact_rwpnal) << "\n";
}

std::vector<Keyword> controls_keywords() {
  return {
      {"CONTROL_TERMINATION", "ENDTIM ENDCYC", false, false,
       [](Reader& rd, Block& b) { rd.control_termination(b); }},
      {"CONTROL_TIMESTEP", "DTINIT TSSFAC DT2MS (< 0 only; LCTM refused)", false, false,
       [](Reader& rd, Block& b) { rd.control_timestep(b); }},
      {"DAMPING_GLOBAL", "LCID VALDMP (directional factors refused)", false, false,
       [](Reader& rd, Block& b) { rd.damping_global(b); }},
      {"CONTROL_DYNAMIC_RELAXATION", "NRCYCK DRTOL DRFCTR DRTERM TSSFDR IDRFLG (0, 1)", false,
       false, [](Reader& rd, Block& b) { rd.control_dynamic_relaxation(b); }},
      {"CONTROL_IMPLICIT_GENERAL", "IMFLAG (0, 1) DT0", false, false,
       [](Reader& rd, Block& b) { rd.control_implicit_general(b); }},
      {"DATABASE_BINARY_D3PLOT", "DT (the VTU output interval)", false, false,
       [](Reader& rd, Block& b) { rd.database_binary_d3plot(b); }},
      {"CONTROL_CONTACT", "SLSFAC RWPNAL", false, false,
       [](Reader& rd, Block& b) { rd.control_contact(b); }},
  };
}

}  // namespace seatfe::io::keywords
