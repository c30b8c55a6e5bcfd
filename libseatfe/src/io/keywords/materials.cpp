// Materials: elastic, hyperelastic rubber (Neo-Hookean), low-density foam, rigid and the
// discrete beams' materials.
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

void Reader::add_material(Material m, const Line* l) {
  if (material_where.count(m.id))
    fail(l, "duplicate material id " + id_str(m.id) + " (first at " +
                material_where[m.id]->where() + ")");
  const bool massless_ok = std::holds_alternative<LinearDiscreteBeam>(m.law);  // joints
  if (!(m.density > 0.0) && !(massless_ok && m.density == 0.0))
    fail(l, "material " + id_str(m.id) + ": density RO must be > 0");
  material_where[m.id] = l;
  model.materials.push_back(std::move(m));
}

void Reader::mat_elastic(Block& b) {
  const std::string title = take_title(b);
  const std::size_t s = 0;
  need_cards(b, s + 1, "a card with MID RO E PR");
  Card c(*b.cards[s], b.name, k8x10, {"MID", "RO", "E", "PR", "DA", "DB", "K"});
  unused_fields(c, {4, 5, 6}, "beam damping and the fluid bulk modulus are not supported");
  LinearElastic le{c.real_required(2), c.real(3)};
  if (!(le.E > 0.0)) c.fail(2, "Young's modulus must be > 0");
  if (!(le.nu > -1.0 && le.nu < 0.5)) c.fail(3, "Poisson's ratio must be in (-1, 0.5)");
  add_material({c.integer_required(0), title, c.real_required(1), le}, b.cards[s]);
}

// *MAT_HYPERELASTIC_RUBBER (MAT_077_H): card 1 MID RO PR N NV G SIGF REF; card 2 (N = 0)
// C10 C01 C11 C20 C02 C30 THERML; optional cards 3.. GI BETAI GJ SIGFJ (viscoelasticity).
// Only C10 is supported: the decoupled Neo-Hookean law (materials.md, NH-0, NH-1).
void Reader::mat_hyperelastic_rubber(Block& b) {
  const std::string title = take_title(b);
  need_cards(b, 2, "card 1 (MID RO PR N NV G SIGF REF) and card 2 (C10 C01 C11 C20 C02 C30)");
  Card c(*b.cards[0], b.name, k8x10, {"MID", "RO", "PR", "N", "NV", "G", "SIGF", "REF"});
  if (c.integer(3) != 0)
    c.fail(3, "N > 0 (constants fitted from test data) is not supported; give C10 on card 2");
  for (int k = 4; k < 8; ++k)
    if (c.real(k) != 0.0)
      c.fail(k, "viscoelasticity and the reference geometry are not supported (must be 0)");
  Card c2(*b.cards[1], b.name, k8x10, {"C10", "C01", "C11", "C20", "C02", "C30", "THERML"});
  for (int k = 1; k < 7; ++k)
    if (c2.real(k) != 0.0) c2.fail(k, "only C10 (Neo-Hookean) is supported; set it to 0");
  for (std::size_t k = 2; k < b.cards.size(); ++k) {
    Card cv(*b.cards[k], b.name, k8x10, {"GI", "BETAI", "GJ", "SIGFJ"});
    for (int q = 0; q < 4; ++q)
      if (cv.real(q) != 0.0) cv.fail(q, "viscoelastic constants are not supported (must be 0)");
  }
  NeoHookean nh{c2.real_required(0), c.real_required(2), NeoHookean::Form::Decoupled};
  if (!(nh.c10 > 0.0)) c2.fail(0, "C10 must be > 0");
  if (!(nh.pr > -1.0 && nh.pr < 0.5)) c.fail(2, "PR must be in (-1, 0.5)");
  add_material({c.integer_required(0), title, c.real_required(1), nh}, b.cards[0]);
}

void Reader::mat_low_density_foam(Block& b) {
  const std::string title = take_title(b);
  const std::size_t s = 0;
  need_cards(b, s + 1, "a card with MID RO E LCID TC HU BETA DAMP");
  Card c(*b.cards[s], b.name, k8x10, {"MID", "RO", "E", "LCID", "TC", "HU", "BETA", "DAMP"});
  LowDensityFoam f;
  f.E = c.real_required(2);
  f.curve_id = c.integer_required(3);
  f.tc = c.real(4, 1e20);
  if (f.tc == 0.0) f.tc = 1e20;
  f.hu = c.blank(5) ? 1.0 : c.real(5);
  f.beta = c.real(6);
  f.damp = c.real(7);
  if (!(f.E > 0.0)) c.fail(2, "tension modulus E must be > 0");
  if (f.hu < 0.0 || f.hu > 1.0) c.fail(5, "HU must be in [0, 1]");
  if (f.beta != 0.0) c.fail(6, "rate effects (BETA > 0) are not supported");
  if (f.damp < 0.0) c.fail(7, "DAMP must be >= 0");
  if (b.cards.size() > s + 1) {
    Card c2(*b.cards[s + 1], b.name, k8x10,
            {"SHAPE", "FAIL", "BVFLAG", "ED", "BETA1", "KCON", "REF"});
    f.shape = c2.blank(0) || c2.real(0) == 0.0 ? 1.0 : c2.real(0);
    if (c2.real(1) != 0.0) c2.fail(1, "failure (FAIL) is not supported");
    if (c2.real(2) != 0.0) c2.fail(2, "bulk viscosity flag (BVFLAG) is not supported");
    if (c2.real(3) != 0.0) c2.fail(3, "ED (Young's relaxation) is not supported");
    if (c2.real(6) != 0.0) c2.fail(6, "REF is not supported");
    if (f.shape <= 0.0) c2.fail(0, "SHAPE must be > 0");
  }
  add_material({c.integer_required(0), title, c.real_required(1), f}, b.cards[s]);
}

void Reader::mat_rigid(Block& b) {
  const std::string title = take_title(b);
  const std::size_t s = 0;
  need_cards(b, s + 1, "card 1 (MID, RO, E, PR ...)");
  Card c(*b.cards[s], b.name, k8x10, {"MID", "RO", "E", "PR", "N", "COUPLE", "M", "ALIAS"});
  unused_fields(c, {4, 5, 6}, "coupling to an external rigid body is not supported");
  RigidMaterial rm;
  rm.E = c.real(2);
  rm.nu = c.real(3);
  if (rm.E < 0.0) c.fail(2, "must be >= 0");
  if (rm.nu < 0.0 || rm.nu >= 0.5) c.fail(3, "Poisson's ratio must be in [0, 0.5)");
  if (b.cards.size() > s + 1) {
    Card c2(*b.cards[s + 1], b.name, k8x10, {"CMO", "CON1", "CON2"});
    rm.cmo = static_cast<int>(c2.integer(0));
    if (rm.cmo != 0 && rm.cmo != 1)
      c2.fail(0, "CMO " + id_str(rm.cmo) + " not supported (0 free, 1 global constraints)");
    rm.con1 = static_cast<int>(c2.integer(1));
    rm.con2 = static_cast<int>(c2.integer(2));
    if (rm.con1 < 0 || rm.con1 > 7) c2.fail(1, "must be 0..7");
    if (rm.con2 < 0 || rm.con2 > 7) c2.fail(2, "must be 0..7");
  }
  Material m{c.integer_required(0), title, c.real(1), rm};
  if (!(m.density > 0.0)) c.fail(1, "density RO must be > 0");
  add_material(m, b.cards[s]);
}

// *MAT_NONLINEAR_ELASTIC_DISCRETE_BEAM (MAT_067): card 1 MID RO LCIDTR LCIDTS LCIDTT
// LCIDRR LCIDRS LCIDRT, the force/moment curve of each local axis (rigid.md, RB-8)
void Reader::mat_nonlinear_discrete_beam(Block& b) {
  const std::string title = take_title(b);
  need_cards(b, 1, "card 1 (MID, RO, LCIDTR ...)");
  Card c(*b.cards[0], b.name, k8x10,
         {"MID", "RO", "LCIDTR", "LCIDTS", "LCIDTT", "LCIDRR", "LCIDRS", "LCIDRT"});
  LinearDiscreteBeam l;
  for (int k = 0; k < 6; ++k) l.curve[k] = c.integer(2 + k);
  if (b.cards.size() > 1) {
    Card c2(*b.cards[1], b.name, k8x10,
            {"LCIDTDR", "LCIDTDS", "LCIDTDT", "LCIDRDR", "LCIDRDS", "LCIDRDT"});
    for (int q = 0; q < 6; ++q)
      if (c2.integer(q) != 0) c2.fail(q, "damping curves are not supported (0: no damping)");
  }
  for (std::size_t k = 2; k < b.cards.size(); ++k) {
    Card cf(*b.cards[k], b.name, k8x10, {"F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8"});
    for (int q = 0; q < 8; ++q)
      if (cf.real(q) != 0.0) cf.fail(q, "failure and yield data are not supported (must be 0)");
  }
  Material m{c.integer_required(0), title, c.real(1), l};
  if (m.density < 0.0) c.fail(1, "density RO must be >= 0");
  beam_curves.push_back({m.id, b.cards[0]});
  add_material(m, b.cards[0]);
}

void Reader::mat_discrete_beam(Block& b) {
  const std::string title = take_title(b);
  need_cards(b, 1, "card 1 (MID, RO, TKR ...)");
  Card c(*b.cards[0], b.name, k8x10, {"MID", "RO", "TKR", "TKS", "TKT", "RKR", "RKS", "RKT"});
  LinearDiscreteBeam l;
  l.tk = Vec3(c.real(2), c.real(3), c.real(4));
  l.rk = Vec3(c.real(5), c.real(6), c.real(7));
  if (l.tk.minCoeff() < 0.0 || l.rk.minCoeff() < 0.0) c.fail(2, "stiffnesses must be >= 0");
  if (b.cards.size() > 1) {
    Card c2(*b.cards[1], b.name, k8x10, {"TDR", "TDS", "TDT", "RDR", "RDS", "RDT"});
    l.td = Vec3(c2.real(0), c2.real(1), c2.real(2));
    l.rd = Vec3(c2.real(3), c2.real(4), c2.real(5));
    if (l.td.minCoeff() < 0.0 || l.rd.minCoeff() < 0.0) c2.fail(0, "dampings must be >= 0");
  }
  if (b.cards.size() > 2) {
    Card c3(*b.cards[2], b.name, k8x10, {"FOR", "FOS", "FOT", "MOR", "MOS", "MOT"});
    for (int q = 0; q < 6; ++q)
      if (c3.real(q) != 0.0) c3.fail(q, "preloads are not supported (must be 0)");
  }
  Material m{c.integer_required(0), title, c.real(1), l};
  if (m.density < 0.0) c.fail(1, "density RO must be >= 0");
  add_material(m, b.cards[0]);
}

void write_materials(const Model& m, std::ostream& out) {
  for (const auto& mat : m.materials) {
    const bool t = !mat.title.empty();
    if (const auto* le = std::get_if<LinearElastic>(&mat.law)) {
      out << (t ? "*MAT_ELASTIC_TITLE\n" : "*MAT_ELASTIC\n");
      if (t) title_line(out, mat.title);
      out << id(mat.id) << "," << num(mat.density) << "," << num(le->E) << "," << num(le->nu)
          << "\n";
    } else if (const auto* nh = std::get_if<NeoHookean>(&mat.law)) {
      if (nh->form != NeoHookean::Form::Decoupled)
        throw InputError("", "material " + id(mat.id) +
                                 ": the logarithmic Neo-Hookean form has no LS-DYNA keyword");
      out << (t ? "*MAT_HYPERELASTIC_RUBBER_TITLE\n" : "*MAT_HYPERELASTIC_RUBBER\n");
      if (t) title_line(out, mat.title);
      out << id(mat.id) << "," << num(mat.density) << "," << num(nh->pr) << ",0\n"
          << num(nh->c10) << "\n";
    } else if (const auto* db = std::get_if<LinearDiscreteBeam>(&mat.law)) {
      if (std::any_of(db->curve.begin(), db->curve.end(), [](Id cid) { return cid != 0; })) {
        out << (t ? "*MAT_NONLINEAR_ELASTIC_DISCRETE_BEAM_TITLE\n"
                  : "*MAT_NONLINEAR_ELASTIC_DISCRETE_BEAM\n");
        if (t) title_line(out, mat.title);
        out << id(mat.id) << "," << num(mat.density);
        for (Id cid : db->curve) out << "," << id(cid);
        out << "\n";
        continue;
      }
      out << (t ? "*MAT_LINEAR_ELASTIC_DISCRETE_BEAM_TITLE\n"
                : "*MAT_LINEAR_ELASTIC_DISCRETE_BEAM\n");
      if (t) title_line(out, mat.title);
      const auto v = [&](const Vec3& a) {
        return num(a.x()) + "," + num(a.y()) + "," + num(a.z());
      };
      out << id(mat.id) << "," << num(mat.density) << "," << v(db->tk) << "," << v(db->rk) << "\n"
          << v(db->td) << "," << v(db->rd) << "\n";
    } else if (const auto* rm = std::get_if<RigidMaterial>(&mat.law)) {
      out << (t ? "*MAT_RIGID_TITLE\n" : "*MAT_RIGID\n");
      if (t) title_line(out, mat.title);
      out << id(mat.id) << "," << num(mat.density) << "," << num(rm->E) << "," << num(rm->nu)
          << "\n"
          << rm->cmo << "," << rm->con1 << "," << rm->con2 << "\n";
    } else {
      const auto& f = std::get<LowDensityFoam>(mat.law);
      out << (t ? "*MAT_LOW_DENSITY_FOAM_TITLE\n" : "*MAT_LOW_DENSITY_FOAM\n");
      if (t) title_line(out, mat.title);
      out << id(mat.id) << "," << num(mat.density) << "," << num(f.E) << "," << id(f.curve_id)
          << "," << num(f.tc) << "," << num(f.hu) << "," << num(f.beta) << "," << num(f.damp)
          << "\n"
          << num(f.shape) << "\n";
    }
  }
}

std::vector<Keyword> materials_keywords() {
  return {
      {"MAT_ELASTIC", "MID RO E PR", true, false, [](Reader& rd, Block& b) { rd.mat_elastic(b); }},
      {"MAT_001", "as MAT_ELASTIC", true, false, [](Reader& rd, Block& b) { rd.mat_elastic(b); }},
      {"MAT_HYPERELASTIC_RUBBER",
       "MID RO PR N NV G SIGF REF; C10 .. C30: C10 only (N > 0, "
       "viscoelasticity and other constants refused)",
       true, false, [](Reader& rd, Block& b) { rd.mat_hyperelastic_rubber(b); }},
      {"MAT_077_H", "as MAT_HYPERELASTIC_RUBBER", true, false,
       [](Reader& rd, Block& b) { rd.mat_hyperelastic_rubber(b); }},
      {"MAT_LOW_DENSITY_FOAM",
       "MID RO E LCID TC HU BETA DAMP; SHAPE (BETA, FAIL, BVFLAG, ED, "
       "REF refused)",
       true, false, [](Reader& rd, Block& b) { rd.mat_low_density_foam(b); }},
      {"MAT_057", "as MAT_LOW_DENSITY_FOAM", true, false,
       [](Reader& rd, Block& b) { rd.mat_low_density_foam(b); }},
      {"MAT_RIGID", "MID RO E PR; CMO CON1 CON2 (CMO 0 or 1)", true, false,
       [](Reader& rd, Block& b) { rd.mat_rigid(b); }},
      {"MAT_LINEAR_ELASTIC_DISCRETE_BEAM", "MID RO TKR .. RKT; TDR .. RDT (preloads refused)", true,
       false, [](Reader& rd, Block& b) { rd.mat_discrete_beam(b); }},
      {"MAT_066", "as MAT_LINEAR_ELASTIC_DISCRETE_BEAM", true, false,
       [](Reader& rd, Block& b) { rd.mat_discrete_beam(b); }},
      {"MAT_NONLINEAR_ELASTIC_DISCRETE_BEAM",
       "MID RO LCIDTR .. LCIDRT (damping curves, failure "
       "refused)",
       true, false, [](Reader& rd, Block& b) { rd.mat_nonlinear_discrete_beam(b); }},
      {"MAT_067", "as MAT_NONLINEAR_ELASTIC_DISCRETE_BEAM", true, false,
       [](Reader& rd, Block& b) { rd.mat_nonlinear_discrete_beam(b); }},
      {"MAT_020", "as MAT_RIGID", true, false, [](Reader& rd, Block& b) { rd.mat_rigid(b); }},
  };
}

}  // namespace seatfe::io::keywords
