// The keyword reader against decks laid out as the LS-DYNA Keyword User's Manual gives them
// (tests/data/decks/layouts, written by a script that types the manual's widths): every field's
// value in the standard layout, the same model from the long and the free layouts, the I10 and
// long suffixes, *PARAMETER, and cards with more than the manual's fields refused.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "seatfe/core/error.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/keyword_writer.hpp"

using namespace seatfe;

namespace {
const std::string kLayouts = std::string(SEATFE_TEST_DATA) + "/decks/layouts/";
const std::string kDecks = std::string(SEATFE_TEST_DATA) + "/decks/";

std::string error_of(const std::string& deck, const std::string& name = "bad.k") {
  try {
    io::read_keyword_string(deck, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(KeywordLayouts, StandardLayoutReadsEveryField) {
  const Model m = io::read_keyword_file(kLayouts + "standard.k");
  EXPECT_EQ(m.title, "layouts: the manual's field widths");
  EXPECT_DOUBLE_EQ(m.controls.end_time, 0.05);  // &ENDT
  EXPECT_DOUBLE_EQ(m.controls.tssfac, 0.8);     // blank DTINIT, TSSFAC in field 2
  EXPECT_DOUBLE_EQ(m.controls.damping, 2.5);
  EXPECT_EQ(m.controls.damping_curve, 0);  // blank LCID
  ASSERT_EQ(m.parts.size(), 2u);
  // *PART card 2 is three I10 fields: an 8-column reader would cut 103001 into 1030
  EXPECT_EQ(m.parts[0].id, 12345678);
  EXPECT_EQ(m.parts[0].title, "flesh block");
  EXPECT_EQ(m.parts[0].section_id, 103001);
  EXPECT_EQ(m.parts[0].material_id, 200000001);  // larger than 99,999,999
  ASSERT_NE(m.find_section(103001), nullptr);
  EXPECT_EQ(m.find_section(103001)->elform, 1);
  const Material* flesh = m.find_material(200000001);
  ASSERT_NE(flesh, nullptr);
  EXPECT_EQ(flesh->title, "flesh");
  EXPECT_DOUBLE_EQ(flesh->density, 1.2e-9);  // *PARAMETER_EXPRESSION DENS
  const auto& nh = std::get<NeoHookean>(flesh->law);
  EXPECT_DOUBLE_EQ(nh.c10, 0.0015);  // card 2 field 1
  EXPECT_DOUBLE_EQ(nh.pr, 0.49);     // card 1 field 3
  const Section* shell = m.find_section(5);
  ASSERT_NE(shell, nullptr);
  EXPECT_TRUE(shell->shell);
  EXPECT_EQ(shell->elform, 9);
  EXPECT_DOUBLE_EQ(shell->thickness, 1.0);
  const auto& le = std::get<LinearElastic>(m.find_material(3)->law);
  EXPECT_DOUBLE_EQ(le.E, 0.5);
  EXPECT_DOUBLE_EQ(le.nu, 0.3);
  ASSERT_EQ(m.num_nodes(), 9u);
  EXPECT_EQ(m.node_ids[0], 10000001);
  EXPECT_EQ(m.coords[0], Vec3(-10.0, -20.0, -5.0));  // negative values in E16 fields
  EXPECT_EQ(m.coords[7], Vec3(-10.0, 20.0, 15.0));
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].element_ids[0], 90000001);
  EXPECT_EQ(m.blocks[0].part_id, 12345678);
  EXPECT_EQ(m.blocks[0].type, ElementType::Hex8);
  EXPECT_EQ(m.blocks[0].connectivity, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  ASSERT_EQ(m.shells.size(), 1u);
  EXPECT_EQ(m.shells[0].part_id, 2);
  EXPECT_EQ(m.shells[0].nn, 4);
  EXPECT_EQ(m.shells[0].nodes[0], 4);
  const NodeSet* set = m.find_node_set(7);  // SID &NSID
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->nodes, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(m.spcs.size(), 2u);  // TC 7 on node 10000009, the set
  EXPECT_EQ(m.spcs[0].nodes, std::vector<int>{8});
  EXPECT_EQ(m.spcs[0].dof, (std::array<bool, 3>{true, true, true}));
  ASSERT_EQ(m.body_loads.size(), 1u);
  EXPECT_DOUBLE_EQ(m.body_loads[0].sf, -9810.0);
  const Curve* c = m.find_curve(1);
  ASSERT_NE(c, nullptr);
  EXPECT_DOUBLE_EQ(c->sfa, 1.0);  // blank: the default
  EXPECT_DOUBLE_EQ(c->sfo, 1.0);
  EXPECT_EQ(c->a, (std::vector<double>{0.0, 1.0}));
}

TEST(KeywordLayouts, LongAndFreeLayoutsGiveTheSameModel) {
  const Model s = io::read_keyword_file(kLayouts + "standard.k");
  const Model l = io::read_keyword_file(kLayouts + "long.k");
  const Model f = io::read_keyword_file(kLayouts + "free.k");
  EXPECT_TRUE(s == l);
  EXPECT_TRUE(s == f);
}

TEST(KeywordLayouts, WriterWritesTheLongLayoutAndReadsBack) {
  const Model s = io::read_keyword_file(kLayouts + "standard.k");
  const std::string text = io::write_keyword_string(s);
  EXPECT_EQ(text.rfind("*KEYWORD LONG=Y\n", 0), 0u);
  EXPECT_EQ(text.find(','), std::string::npos) << "fixed columns, no free format";
  // *MAT_HYPERELASTIC_RUBBER as the manual has it: C10 on card 2, field 1
  const auto at = text.find("*MAT_HYPERELASTIC_RUBBER_TITLE\nflesh\n");
  ASSERT_NE(at, std::string::npos);
  const std::string card2 =
      text.substr(text.find('\n', text.find('\n', text.find('\n', at) + 1) + 1) + 1, 20);
  EXPECT_EQ(card2, std::string(14, ' ') + "0.0015");
  EXPECT_TRUE(io::read_keyword_string(text, "again.k") == s);
}

TEST(KeywordLayouts, SuffixesSelectTheLayoutOfOneKeyword) {
  // *NODE % is I10, 3E16, 2I10; *ELEMENT_SOLID % ten I10 fields; ids past 99,999,999
  std::string d =
      "*KEYWORD\n*PART\np\n         1         1         1\n*SECTION_SOLID\n1,1\n"
      "*MAT_ELASTIC\n1,1e-9,1,0.3\n*NODE %\n";
  const double x[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int k = 0; k < 8; ++k) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%10d%16.1f%16.1f%16.1f", 123456780 + k, x[k][0], x[k][1],
                  x[k][2]);
    d += std::string(buf) + "\n";
  }
  d += "*ELEMENT_SOLID %\n";
  char e[120];
  std::snprintf(e, sizeof e, "%10d%10d", 1234567890, 1);
  d += e;
  for (int k = 0; k < 8; ++k) {
    std::snprintf(e, sizeof e, "%10d", 123456780 + k);
    d += e;
  }
  d += "\n*CONTROL_TERMINATION +\n";
  d += std::string(16, ' ') + "0.25" + std::string(19, ' ') + "9\n";  // two 20-column fields
  const Model m = io::read_keyword_string(d, "i10.k");
  EXPECT_EQ(m.node_ids[7], 123456787);
  EXPECT_EQ(m.blocks[0].element_ids[0], 1234567890);
  EXPECT_EQ(m.blocks[0].connectivity[6], 6);
  EXPECT_DOUBLE_EQ(m.controls.end_time, 0.25);
  EXPECT_EQ(m.controls.end_cycles, 9);
  // '-' takes one keyword of a long deck back to the standard widths
  const Model s = io::read_keyword_string(
      "*KEYWORD LONG=Y\n*CONTROL_TERMINATION -\n      0.25         9\n", "minus.k");
  EXPECT_DOUBLE_EQ(s.controls.end_time, 0.25);
  EXPECT_EQ(s.controls.end_cycles, 9);
}

TEST(KeywordLayouts, FieldsPastTheCardAreRefused) {
  // a seventh field on *NODE (I8, 3E16, 2I8 end at column 72)
  EXPECT_NE(error_of("*KEYWORD\n*NODE\n       1             0.0             0.0             0.0"
                     "       0       0       5\n")
                .find("bad.k:3: *NODE: text past column 72 ('5'): the card has 6 fields"),
            std::string::npos);
  EXPECT_NE(error_of("*KEYWORD\n*CONTROL_TERMINATION\n1,2,3,4,5,6,7,8,9\n")
                .find("bad.k:3: *CONTROL_TERMINATION: 9 comma-separated fields, the card has 8"),
            std::string::npos);
  // a long-format card in a standard deck is named as such
  std::string long_card;
  for (const char* f : {"0.25", "9", "0", "0", "1e6"})
    long_card += std::string(20 - std::string(f).size(), ' ') + f;
  EXPECT_NE(error_of("*KEYWORD\n*CONTROL_TERMINATION\n" + long_card + "\n")
                .find("text past column 80 ('1e6'): the card has 8 fields (a long-format card "
                      "needs *KEYWORD LONG=Y"),
            std::string::npos);
}

TEST(KeywordLayouts, ParametersAreSubstitutedAndChecked) {
  const Model m = io::read_keyword_string(
      "*KEYWORD\n*PARAMETER\nR t,0.5,I n,3,C s,x\n*PARAMETER_EXPRESSION\n"
      "R u,max(t*2,0.1)**2 + sqrt(16) - n\n*CONTROL_TERMINATION\n&u,&n\n"
      "*CONTROL_TIMESTEP\n,&t\n*LOAD_BODY_Z\n0,-&t\n",
      "p.k");
  EXPECT_DOUBLE_EQ(m.controls.end_time, 2.0);  // 1^2 + 4 - 3
  EXPECT_EQ(m.controls.end_cycles, 3);
  EXPECT_DOUBLE_EQ(m.controls.tssfac, 0.5);
  EXPECT_DOUBLE_EQ(m.body_loads[0].sf, -0.5);  // -&t
  EXPECT_NE(
      error_of("*KEYWORD\n*CONTROL_TERMINATION\n&nope\n").find("parameter &NOPE is not defined"),
      std::string::npos);
  EXPECT_NE(error_of("*KEYWORD\n*PARAMETER\nR a,1\n*PARAMETER\nR a,2\n").find("already defined"),
            std::string::npos);
  EXPECT_NE(error_of("*KEYWORD\n*PARAMETER_EXPRESSION\nR a,(1+\n").find("missing"),
            std::string::npos);
  EXPECT_NE(error_of("*KEYWORD\n*PARAMETER_EXPRESSION\nR a,1/0\n").find("division by zero"),
            std::string::npos);
  EXPECT_NE(error_of("*KEYWORD\n*PARAMETER\nX a,1\n").find("the type, R, I or C"),
            std::string::npos);
}

TEST(KeywordLayouts, BeamElementsAreEightColumnFields) {
  std::string d = file_text(kDecks + "joint.k");
  const std::string free_beam = "*ELEMENT_BEAM\n1,3,91,92\n";
  ASSERT_NE(d.find(free_beam), std::string::npos);
  d.replace(d.find(free_beam), free_beam.size(),
            "*ELEMENT_BEAM\n12345678       3      91      92\n");
  const Model m = io::read_keyword_string(d, "beam.k");
  ASSERT_EQ(m.beams.size(), 1u);
  EXPECT_EQ(m.beams[0].id, 12345678);
  EXPECT_EQ(m.beams[0].part_id, 3);
  EXPECT_EQ(m.node_ids[m.beams[0].n2], 92);
}

TEST(KeywordLayouts, EmptyDeckNamesTheFile) {
  EXPECT_EQ(error_of("", "empty.k"),
            "empty.k: no keyword found: the deck is empty or not an LS-DYNA keyword deck");
  EXPECT_EQ(error_of("$ only a comment\n\n", "c.k"),
            "c.k: no keyword found: the deck is empty or not an LS-DYNA keyword deck");
}

// The catalogue behind `seatfe solve --keywords` and the user guide is the registry's: every
// keyword the reader supports, with the cards it reads; and each keyword's _TITLE and _ID
// options reach its reader (which then asks for the cards the empty block lacks) instead of
// being refused as unknown keywords.
TEST(KeywordLayouts, CatalogueAndOptionsComeFromTheRegistry) {
  std::set<std::string> registered;
  for (const char* const* k = io::supported_keywords(); *k; ++k) registered.insert(*k + 1);
  std::set<std::string> catalogued;
  for (const auto& e : io::keyword_catalogue()) {
    if (e.refused) continue;
    catalogued.insert(e.keyword);
    EXPECT_FALSE(e.cards.empty()) << e.keyword;
    if (!e.title) continue;
    const std::string m = error_of("*KEYWORD\n*" + e.keyword + "_TITLE\n", "t.k");
    EXPECT_EQ(m.find("not supported"), std::string::npos) << e.keyword << ": " << m;
    EXPECT_NE(m.find("expected"), std::string::npos) << e.keyword << ": " << m;
  }
  EXPECT_EQ(catalogued, registered);
  EXPECT_EQ(registered.count("INCLUDE"), 1u);  // the include loader's keywords are listed too
  for (const char* k : {"BOUNDARY_SPC_SET", "BOUNDARY_PRESCRIBED_MOTION_SET", "RIGIDWALL_PLANAR"}) {
    const std::string m = error_of(std::string("*KEYWORD\n*") + k + "_ID\n", "t.k");
    EXPECT_NE(m.find("the ID card"), std::string::npos) << k << ": " << m;
  }
  EXPECT_NE(error_of("*KEYWORD\n*NODE_TITLE\n", "t.k").find("not supported"), std::string::npos);
}

// The second layout model: every other supported keyword, each field checked.
TEST(KeywordLayouts, BodiesJointsFoamAndContactInTheStandardLayout) {
  const Model m = io::read_keyword_file(kLayouts + "bodies_standard.k");
  const Controls& c = m.controls;
  EXPECT_DOUBLE_EQ(c.end_time, 0.5);
  EXPECT_EQ(c.end_cycles, 100000);
  EXPECT_DOUBLE_EQ(c.dt_init, 1e-6);
  EXPECT_DOUBLE_EQ(c.tssfac, 0.9);
  EXPECT_DOUBLE_EQ(c.dt2ms, -2e-6);
  EXPECT_EQ(c.dr_check_cycles, 100);
  EXPECT_DOUBLE_EQ(c.dr_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(c.dr_factor, 0.99);
  EXPECT_DOUBLE_EQ(c.dr_end_time, 0.25);
  EXPECT_DOUBLE_EQ(c.dr_tssfac, 0.5);
  EXPECT_TRUE(c.dynamic_relaxation);
  EXPECT_FALSE(c.implicit);
  EXPECT_DOUBLE_EQ(c.implicit_dt0, 0.01);
  EXPECT_DOUBLE_EQ(c.contact_slsfac, 0.2);
  EXPECT_DOUBLE_EQ(c.contact_rwpnal, -1.5);
  EXPECT_DOUBLE_EQ(c.output_interval, 0.05);
  EXPECT_EQ(c.damping_curve, 22);
  // materials
  const auto* ground = std::get_if<RigidMaterial>(&m.find_material(11)->law);
  ASSERT_NE(ground, nullptr);
  EXPECT_EQ(m.find_material(11)->title, "ground");
  EXPECT_DOUBLE_EQ(m.find_material(11)->density, 7.8e-9);
  EXPECT_DOUBLE_EQ(ground->E, 210000.0);
  EXPECT_EQ(ground->cmo, 1);
  EXPECT_EQ(ground->con1, 7);
  EXPECT_EQ(ground->con2, 7);
  EXPECT_NE(std::get_if<RigidMaterial>(&m.find_material(12)->law), nullptr);  // *MAT_020
  const auto& hinge = std::get<LinearDiscreteBeam>(m.find_material(13)->law);
  EXPECT_EQ(hinge.tk, Vec3(1000, 1100, 1200));
  EXPECT_EQ(hinge.rk, Vec3(0, 1e4, 2e4));
  EXPECT_EQ(hinge.td, Vec3(1, 2, 3));
  EXPECT_EQ(hinge.rd, Vec3(0, 0.5, 0));
  const auto& stop = std::get<LinearDiscreteBeam>(m.find_material(14)->law);
  EXPECT_EQ(stop.curve, (std::array<Id, 6>{0, 0, 0, 21, 0, 21}));
  EXPECT_EQ(m.find_material(14)->title, "stop");
  const auto& foam = std::get<LowDensityFoam>(m.find_material(15)->law);
  EXPECT_DOUBLE_EQ(foam.E, 0.05);
  EXPECT_EQ(foam.curve_id, 20);
  EXPECT_DOUBLE_EQ(foam.tc, 1e20);  // blank TC: no cut-off
  EXPECT_DOUBLE_EQ(foam.hu, 0.65);
  EXPECT_DOUBLE_EQ(foam.damp, 0.1);
  EXPECT_DOUBLE_EQ(foam.shape, 8.0);
  // curves
  const Curve& fc = *m.find_curve(20);
  EXPECT_EQ(fc.title, "foam");
  EXPECT_DOUBLE_EQ(fc.sfa, 1.0);
  EXPECT_DOUBLE_EQ(fc.sfo, 1.15);
  EXPECT_EQ(fc.o, (std::vector<double>{0.0, 3.74e-3, 9.31e-3}));
  const Curve& jc = *m.find_curve(21);
  EXPECT_DOUBLE_EQ(jc.sfa, 2.0);
  EXPECT_DOUBLE_EQ(jc.sfo, 3.0);
  EXPECT_DOUBLE_EQ(jc.offa, 0.01);
  EXPECT_DOUBLE_EQ(jc.offo, -0.02);
  EXPECT_EQ(jc.a, (std::vector<double>{-1.0, 1.0}));
  EXPECT_EQ(m.find_curve(22)->sidr, 1);
  // sections and parts
  EXPECT_TRUE(m.find_section(2)->beam);
  EXPECT_EQ(m.find_section(2)->elform, 6);
  const GivenInertia& gi = *m.find_part(2)->inertia;
  EXPECT_EQ(gi.xc, Vec3(5, 5, -20));
  EXPECT_DOUBLE_EQ(gi.mass, 3e-4);
  EXPECT_DOUBLE_EQ(gi.inertia(0, 0), 0.05);
  EXPECT_DOUBLE_EQ(gi.inertia(2, 2), 0.002);
  EXPECT_EQ(m.find_part(4)->material_id, 15);
  // elements and constraints
  ASSERT_EQ(m.beams.size(), 2u);
  EXPECT_EQ(m.beams[0].id, 12345678);
  EXPECT_EQ(m.beams[0].part_id, 3);
  EXPECT_EQ(m.node_ids[m.beams[1].n2], 94);
  ASSERT_EQ(m.extra_nodes.size(), 3u);
  EXPECT_EQ(m.extra_nodes[2].part_id, 2);
  EXPECT_EQ(m.extra_nodes[2].set_id, 9);
  EXPECT_EQ(m.extra_nodes[2].nodes.size(), 2u);
  ASSERT_EQ(m.rigid_motions.size(), 1u);
  EXPECT_EQ(m.rigid_motions[0].dof, 3);
  EXPECT_EQ(m.rigid_motions[0].vad, 2);
  EXPECT_DOUBLE_EQ(m.rigid_motions[0].sf, -1.0);
  const InitialVelocity& iv = m.initial_velocities.at(0);
  EXPECT_EQ(iv.part_id, 2);
  EXPECT_DOUBLE_EQ(iv.omega, 3.0);
  EXPECT_EQ(iv.v, Vec3(0, -1.5, 0));
  EXPECT_EQ(iv.centre, Vec3(5, 5, 0));
  EXPECT_EQ(iv.axis, Vec3(1, 0, 0));
  // segments, pressure, cavity
  const SegmentSet& ss = *m.find_segment_set(30);
  EXPECT_EQ(ss.title, "cushion top");
  ASSERT_EQ(ss.segments.size(), 2u);
  EXPECT_EQ(ss.segments[1][3], ss.segments[1][2]);  // N4 = 0: a triangle
  EXPECT_DOUBLE_EQ(m.pressure_loads.at(0).sf, 0.01);
  EXPECT_EQ(m.cavities.at(0).id, 17);
  EXPECT_EQ(m.cavities.at(0).segment_set, 30);
  EXPECT_DOUBLE_EQ(m.cavities.at(0).bulk, 2.5);
  // contact and walls
  EXPECT_EQ(m.find_part_set(40)->parts, (std::vector<Id>{1, 2}));
  const ContactInterface& ci = m.contacts.at(0);
  EXPECT_EQ(ci.id, 7);
  EXPECT_EQ(ci.title, "cushion to bodies");
  EXPECT_EQ(ci.slave, (SurfaceRef{SurfaceRef::Kind::PartSet, 40}));
  EXPECT_EQ(ci.master, (SurfaceRef{SurfaceRef::Kind::Part, 4}));
  EXPECT_DOUBLE_EQ(ci.fs, 0.5);
  EXPECT_DOUBLE_EQ(ci.fd, 0.4);
  EXPECT_DOUBLE_EQ(ci.dc, 0.01);
  EXPECT_DOUBLE_EQ(ci.sfs, 1.0);  // blank
  EXPECT_DOUBLE_EQ(ci.sfm, 2.0);
  EXPECT_EQ(ci.soft, 1);
  EXPECT_DOUBLE_EQ(ci.sofscl, 0.3);
  EXPECT_EQ(ci.initial, InitialPenetration::Baseline);
  ASSERT_EQ(m.rigid_walls.size(), 2u);
  const RigidWall& floor = m.rigid_walls[0];
  EXPECT_EQ(floor.node_set, 9);
  EXPECT_DOUBLE_EQ(floor.stiffness_scale, 2.0);
  EXPECT_EQ(floor.tail, Vec3(0, 0, -30));
  EXPECT_DOUBLE_EQ(floor.friction, 0.3);
  const RigidWall& ball = m.rigid_walls[1];
  EXPECT_EQ(ball.shape, RigidWall::Shape::Sphere);
  EXPECT_DOUBLE_EQ(ball.radius, 10.0);
  EXPECT_EQ(ball.motion_curve, 22);
  EXPECT_EQ(ball.motion_kind, 0);
  EXPECT_EQ(ball.motion_dir, Vec3(0, 0, -1));
  // motions and loads
  const PrescribedMotion& pm = m.motions.at(0);
  EXPECT_EQ(pm.set_id, 8);
  EXPECT_EQ(pm.dof, 3);
  EXPECT_EQ(pm.kind, PrescribedMotion::Kind::Displacement);
  EXPECT_DOUBLE_EQ(pm.sf, 0.5);
  EXPECT_DOUBLE_EQ(pm.death, 1e28);  // blank: never
  EXPECT_DOUBLE_EQ(pm.birth, 0.1);
  ASSERT_EQ(m.nodal_loads.size(), 2u);
  EXPECT_DOUBLE_EQ(m.nodal_loads[0].sf, -2.5);
  EXPECT_EQ(m.nodal_loads[0].dof, 1);
  EXPECT_DOUBLE_EQ(m.nodal_loads[1].sf, 1.0);  // blank SF
  EXPECT_EQ(m.nodal_loads[1].nodes.size(), 4u);
  ASSERT_EQ(m.body_loads.size(), 2u);
  EXPECT_EQ(m.body_loads[0].direction, 0);
  EXPECT_DOUBLE_EQ(m.body_loads[0].sf, 100.0);
  EXPECT_EQ(m.body_loads[1].direction, 1);
  EXPECT_DOUBLE_EQ(m.body_loads[1].sf, 1.0);
  EXPECT_NO_THROW(m.validate());
}

TEST(KeywordLayouts, BodiesInTheLongAndFreeLayoutsGiveTheSameModel) {
  const Model s = io::read_keyword_file(kLayouts + "bodies_standard.k");
  EXPECT_TRUE(s == io::read_keyword_file(kLayouts + "bodies_long.k"));
  EXPECT_TRUE(s == io::read_keyword_file(kLayouts + "bodies_free.k"));
  EXPECT_TRUE(s == io::read_keyword_string(io::write_keyword_string(s), "again.k"));
}
