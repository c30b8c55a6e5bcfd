#pragma once
// The keyword reader's state while it reads a deck: the model being filled, the raw records
// resolved at the end (ids to indices, sets), where each came from for messages, and the
// helpers every keyword's reading uses. Each keyword family's file defines its readers.
#include <array>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/card_reader.hpp"
#include "io/parameter_expression.hpp"
#include "io/set_definitions.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/io/keyword_reader.hpp"

namespace seatfe::io::keywords {

using detail::Card;
using detail::Line;
using SetOf = detail::SetDefinition::Of;

inline const std::vector<int> k8x10(8, 10);
inline const std::vector<int> k10x8(10, 8);

struct Block {
  std::string name;  // keyword without '*', upper case, options stripped of _TITLE
  bool has_title = false;
  bool has_id = false;  // the _ID option: an ID HEADING card first
  const Line* head = nullptr;
  std::vector<const Line*> cards;      // non-blank data cards
  std::vector<const Line*> all_cards;  // including blank ones (titles), trailing blanks cut
};

inline std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

struct RawElement {
  Id id, pid;
  std::array<Id, 8> n;
  int nn;
  const Line* where;
};
struct RawSpc {
  Id set_id, node_id;
  std::array<bool, 3> dof;
  const Line* where;
};

struct Reader {
  Model model;
  ReadOptions opt;
  detail::ParameterTable params;
  std::map<std::string, const Line*> param_where;
  std::vector<Id> node_ids;
  std::vector<const Line*> node_where;
  std::vector<RawElement> elements;
  std::vector<detail::SetDefinition> set_defs;  ///< node and part sets, resolved at the end
  std::vector<RawSpc> spcs;
  std::vector<std::pair<PrescribedMotion, const Line*>> motions;
  std::map<Id, const Line*> part_where, section_where, material_where, curve_where;
  std::vector<std::pair<BodyLoad, const Line*>> body_loads;
  struct RawNodalLoad {
    NodalLoad load;
    Id node_id;
    const Line* where;
  };
  std::vector<RawNodalLoad> nodal_loads;
  std::vector<std::pair<PressureLoad, const Line*>> pressure_loads;
  const Line* damping_where = nullptr;
  struct RawSegmentSet {
    Id id;
    std::string title;
    std::vector<std::array<Id, 4>> segments;
    std::vector<const Line*> where;
    const Line* head;
  };
  std::vector<RawSegmentSet> segment_sets;
  std::vector<std::pair<ContactInterface, const Line*>> contacts;
  struct RawWall {
    RigidWall wall;
    const Line* where;
  };
  std::vector<RawWall> walls;
  std::vector<std::pair<InitialVelocity, const Line*>> initial_velocities;
  struct RawBeam {
    Id id, pid, n1, n2;
    const Line* where;
  };
  std::vector<RawBeam> raw_beams;
  std::vector<std::pair<Id, const Line*>> beam_curves;  ///< MAT_067 materials, checked at the end
  struct RawShell {
    Id id, pid;
    std::array<Id, 4> n;
    const Line* where;
  };
  std::vector<RawShell> raw_shells;
  struct RawExtra {
    Id pid, id;
    bool by_set;
    const Line* where;
  };
  std::vector<RawExtra> raw_extra;
  std::vector<std::pair<MergedRigidBodies, const Line*>> raw_merges;
  std::vector<std::pair<Cavity, const Line*>> cavities;
  std::vector<std::pair<RigidMotion, const Line*>> raw_rigid_motions;

  // Fields of a card whose options seatfe does not have: blank or 0, else refused by name.
  static void unused_fields(const Card& c, std::initializer_list<int> fields, const char* why) {
    for (int k : fields)
      if (!c.blank(k) && c.real(k) != 0.0) c.fail(k, std::string(why) + " (leave it blank or 0)");
  }
  [[noreturn]] static void fail(const Line* l, const std::string& m) {
    throw InputError(l ? l->where() : "", m);
  }
  static std::string id_str(Id id) { return std::to_string(id); }

  void need_cards(const Block& b, std::size_t n, const std::string& what) {
    if (b.cards.size() < n)
      fail(b.head,
           "*" + b.name + ": expected " + what + ", found " +
               (b.cards.size() == 0 ? "no data card"
                                    : "only " + std::to_string(b.cards.size()) + " card(s)") +
               " (truncated keyword)");
  }
  // With the _TITLE option the first card (possibly blank) is the title; returns the title
  // and removes it from the data cards.
  // With the _ID option the first card is ID (I10) and HEADING (A70); returns the id and removes
  // the card. `one` keywords take one data card after it (repeat the keyword for more).
  Id take_id(Block& b, bool one) {
    if (!b.has_id) return 0;
    need_cards(b, 1, "the ID card (ID, HEADING)");
    Card c(*b.cards[0], b.name + "_ID", {10, 70}, {"ID", "HEADING"});
    const Id id = c.integer_required(0);
    b.cards.erase(b.cards.begin());
    if (one && b.cards.size() != 1)
      fail(b.head, "*" + b.name + "_ID: one data card follows the ID card (found " +
                       std::to_string(b.cards.size()) + "); repeat the keyword for more");
    return id;
  }
  std::string take_title(Block& b) {
    if (!b.has_title) return "";
    if (b.all_cards.empty()) need_cards(b, 1, "a title card");
    const Line* t = b.all_cards.front();
    if (!b.cards.empty() && b.cards.front() == t) b.cards.erase(b.cards.begin());
    return trimmed(t->text);
  }

  void define_parameter(const std::string& name, const std::string& value, const Line* l) {
    if (name.empty()) fail(l, "*PARAMETER: a parameter without a name");
    if (auto it = param_where.find(name); it != param_where.end())
      fail(l, "*PARAMETER: " + name + " is already defined (at " + it->second->where() + ")");
    params[name] = value;
    param_where[name] = l;
  }
  static std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  // *PARAMETER: PRMR1 VAL1 ... PRMR4 VAL4; PRMR is the type (R, I or C) and the name
  // (user-guide.md, "Parameters").
  void parameter(Block& b);
  // *PARAMETER_EXPRESSION: PRMR (A10) and EXPRESSION (A70), one per card.
  void parameter_expression(Block& b);

  void node(Block& b);

  void element_solid(Block& b);

  /// A part's PID SECID MID card under its heading.
  Part part_card(const Line& card, const Line& heading, const char* keyword);
  /// Adds a part, refusing a second one with its id.
  void add_part(const Part& p, const Line* where);

  // *PART_CONTACT: heading; PID SECID MID ...; FS FD DC VC OPTT SFT SSF CPARM8. The part's own
  // contact parameters are not used by the interfaces, so only a blank contact card is read.
  void part_contact(Block& b);
  // *HOURGLASS: HGID IHQ QM IBQ Q1 Q2 QB VDC QW; the stiffness forms take QM (elements.md,
  // EL-8); the viscous forms and the bulk viscosity coefficients are not available.
  void hourglass(Block& b);
  void part(Block& b);

  // *PART_INERTIA: heading; PID SECID MID ...; XC YC ZC TM IRCS NODEID; IXX IXY IXZ IYY IYZ
  // IZZ; VTX VTY VTZ VRX VRY VRZ (rigid.md, RB-9)
  void part_inertia(Block& b);

  void section_solid(Block& b);

  void add_material(Material m, const Line* l);

  void mat_elastic(Block& b);

  // *MAT_HYPERELASTIC_RUBBER (MAT_077_H): card 1 MID RO PR N NV G SIGF REF; card 2 (N = 0)
  // C10 C01 C11 C20 C02 C30 THERML; optional cards 3.. GI BETAI GJ SIGFJ (viscoelasticity).
  // Only C10 is supported: the decoupled Neo-Hookean law (materials.md, NH-0, NH-1).
  void mat_hyperelastic_rubber(Block& b);

  void mat_low_density_foam(Block& b);

  void mat_rigid(Block& b);
  void initial_velocity_generation(Block& b);
  void section_beam(Block& b);
  // *SECTION_SHELL: card 1 SECID ELFORM ...; card 2 T1 T2 T3 T4 ... (membranes, EL-M1)
  void section_shell(Block& b);
  // *ELEMENT_SHELL: EID PID N1 N2 N3 N4 (N4 = 0 or N3: a triangle)
  void element_shell(Block& b);
  // *MAT_NONLINEAR_ELASTIC_DISCRETE_BEAM (MAT_067): card 1 MID RO LCIDTR LCIDTS LCIDTT
  // LCIDRR LCIDRS LCIDRT, the force/moment curve of each local axis (rigid.md, RB-8)
  void mat_nonlinear_discrete_beam(Block& b);
  void mat_discrete_beam(Block& b);
  void element_beam(Block& b);
  void extra_nodes(Block& b, bool by_set);
  // *AIRBAG_LINEAR_FLUID[_ID]: card 1 SID SIDTYP ...; card 2 BULK RO LCINT LCOUTT LCOUTP ...
  void airbag_linear_fluid(Block& b, bool with_id);
  void prescribed_motion_rigid(Block& b);
  void constrained_rigid_bodies(Block& b);
  void define_curve(Block& b);

  using SetOf = detail::SetDefinition::Of;
  using RuleKind = detail::SetRule::Kind;
  // A set's first card (SID ...) and the definition it opens; a second set of the same kind
  // and id is refused.
  detail::SetDefinition& open_set(Block& b, SetOf of);
  // The eight ids of each card after the first, zeros left out.
  std::vector<Id> listed(const Block& b, const char* name);
  // *SET_NODE[_LIST] and *SET_PART[_LIST]: SID; eight ids a card
  void set_list(Block& b, SetOf of);
  // _LIST_GENERATE: SID; B1 E1 .. B4 E4, the ids from each B to its E
  void set_generate(Block& b, SetOf of);
  // _ADD: SID; DSID1 .. DSID8, other sets of the kind; a negative id closes a range of sets
  void set_add(Block& b, SetOf of);
  // _GENERAL: SID; OPTION E1 .. E7 (user-guide.md, "Sets"): ALL, NODE, PART, SET for node
  // sets, ALL and PART for part sets, each with its D... removal
  void set_general(Block& b, SetOf of);

  std::array<bool, 3> dofs(const Card& c, int first);

  void spc(Block& b, bool by_set);

  void prescribed_motion_set(Block& b);

  void load_body(Block& b, int dir);

  void load_node(Block& b, bool by_set);

  // *LOAD_SEGMENT_SET: SSID LCID SF AT (a follower pressure, loads.md LD-1)
  void load_segment_set(Block& b);

  void control_termination(Block& b);

  void control_timestep(Block& b);

  void damping_global(Block& b);

  void control_dynamic_relaxation(Block& b);

  void control_implicit_general(Block& b);

  void database_binary_d3plot(Block& b);

  // ---- resolution: ids -> indices, every reference checked, with the line that made it ----

  void set_segment(Block& b);
  // *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE[_TIEBREAK][_ID] (contact.md)
  void contact_surface_to_surface(Block& b, bool tiebreak, bool with_id);
  void control_contact(Block& b);
  /// Card 3 of a finite flat wall: the L edge and the two lengths (contact.md, CT-7).
  static void flat_extent(Block& b, RigidWall& w);
  void rigidwall_planar(Block& b, bool finite = false);
  void rigidwall_geometric(Block& b, RigidWall::Shape shape, bool motion);

  // Node and part sets from their definitions, in deck order (set_definitions.hpp).
  template <class NodeIndex>
  void resolve_sets(const std::unordered_map<Id, int>& node_index, NodeIndex nidx);

  void resolve();
  std::unordered_map<Id, int> node_index_;          ///< node id -> index, from index_nodes()
  std::unordered_map<Id, const Line*> elem_where_;  ///< solid element id -> its card
  void index_nodes();
  void resolve_elements();
  void check_parts_and_materials();
  void resolve_boundaries_and_loads();
  void resolve_contacts_and_walls();
  void resolve_bodies_and_constraints();
  /// The index of node `id`; `who` refers to it at `l` (the error when it is not defined).
  int node_of(Id id, const Line* l, const std::string& who) const;
  /// The nodes of node set `sid`; `who` refers to it at `l`.
  std::vector<int> set_nodes_of(Id sid, const Line* l, const std::string& who) const;

  // An element inverted or degenerate in the input is reported at its card.
  void check_geometry(const std::unordered_map<Id, const Line*>& where);
};

}  // namespace seatfe::io::keywords
