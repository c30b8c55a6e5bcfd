#include "discretisation.hpp"

#include <Eigen/Dense>
#include <array>
#include <sstream>

#include "seatfe/core/error.hpp"

namespace seatfe::solve::detail {

namespace {

/// *PART_INERTIA (RB-9): the body's nodal masses redistributed so they add to the given mass
/// and have the given centre (so gravity's force and moment are the given body's): the least
/// change sum (w - w0)^2 / w0 of the mass shares w under sum w = 1, sum w X = xc, nodes
/// without mass keeping none. Throws InputError when a share would turn negative.
void give_inertia(const Part& p, const std::vector<int>& nodes, const std::vector<double>& X,
                  std::vector<double>& mass) {
  const GivenInertia& g = *p.inertia;
  double m0 = 0.0;
  for (int n : nodes) m0 += mass[n];
  if (!(m0 > 0.0))
    throw InputError("", "*PART_INERTIA part " + std::to_string(p.id) + ": the part has no mass");
  // w = w0 (1 + a^T lambda), a = (1, X); (sum w0 a a^T) lambda = (1, xc) - sum w0 a
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs(1.0, g.xc.x(), g.xc.y(), g.xc.z());
  for (int n : nodes) {
    const double w0 = mass[n] / m0;
    const Eigen::Vector4d a(1.0, X[3 * n], X[3 * n + 1], X[3 * n + 2]);
    A += w0 * a * a.transpose();
    rhs -= w0 * a;
  }
  const Eigen::Vector4d lambda = A.ldlt().solve(rhs);
  for (int n : nodes) {
    const double w0 = mass[n] / m0;
    const double w =
        w0 * (1.0 + Eigen::Vector4d(1.0, X[3 * n], X[3 * n + 1], X[3 * n + 2]).dot(lambda));
    if (w < 0.0)
      throw InputError("", "*PART_INERTIA part " + std::to_string(p.id) +
                               ": the given centre of mass lies too far from the part's nodes "
                               "for their masses to carry it");
    mass[n] = g.mass * w;
  }
}

}  // namespace

Discretisation::Discretisation(const Model& model) {
  model.validate();
  if (model.blocks.empty() && model.shells.empty()) throw InputError("", "model has no elements");
  elements_and_masses(model);
  const std::vector<int> body_of = rigid_owners(model);
  make_bodies(model, body_of);
  make_joints(model, body_of);
  constrain_dofs(model, body_of);
}

/// the element blocks, their nodal-pressure corrections, the membranes and the lumped masses;
/// nodes on no element fixed
void Discretisation::elements_and_masses(const Model& model) {
  const std::size_t nn = model.num_nodes();
  for (const auto& c : model.curves) curves[c.id] = &c;
  X.resize(3 * nn);
  for (std::size_t i = 0; i < nn; ++i)
    for (int k = 0; k < 3; ++k) X[3 * i + k] = model.coords[i][k];
  for (const auto& eb : model.blocks) blocks.push_back(element::SolidBlock::build(eb, model));
  for (const auto& b : blocks)  // ELFORM 13 blocks: their nodal volumes (elements.md, EL-17)
    nodal_pressure.push_back(b.formulation == SolidFormulation::NodalPressure && !b.rigid
                                 ? element::NodalPressure(b)
                                 : element::NodalPressure());
  mass.assign(nn, 0.0);
  for (const auto& b : blocks)
    for (std::size_t e = 0; e < b.size(); ++e)
      for (int q = 0; q < b.npe; ++q)  // row-sum lumping (explicit.md, EX-1)
        mass[b.conn[e * b.npe + q]] += b.density * b.volume[e] / b.npe;
  membranes = element::Membranes(model);
  membranes.lump_mass(mass);
  dof_kind.assign(3 * nn, kFree);
  for (std::size_t i = 0; i < nn; ++i)
    if (mass[i] == 0.0)
      for (int k = 0; k < 3; ++k) dof_kind[3 * i + k] = kFixed;  // node on no element
}

namespace {

/// the part whose rigid body `pid` joins: merged bodies (*CONSTRAINED_RIGID_BODIES) follow a
/// slave part to its master (RB-1)
Id body_part(const Model& model, Id pid) {
  for (int guard = 0; guard < 100; ++guard) {
    bool moved = false;
    for (const auto& mr : model.merged_rigid_bodies)
      if (mr.slave == pid) {
        pid = mr.master;
        moved = true;
      }
    if (!moved) return pid;
  }
  throw InputError(
      "", "*CONSTRAINED_RIGID_BODIES: the merges of part " + std::to_string(pid) + " form a cycle");
}

}  // namespace

/// each node's rigid body (-1: none): the nodes of each *MAT_RIGID part and the extra nodes a
/// body carries (rigid.md, RB-1); the bodies created, empty, in order of their parts
std::vector<int> Discretisation::rigid_owners(const Model& model) {
  std::vector<int> body_of(model.num_nodes(), -1);
  for (std::size_t k = 0; k < model.blocks.size(); ++k) {
    const auto& eb = model.blocks[k];
    if (!model.is_rigid_part(eb.part_id)) continue;
    const Id owner = body_part(model, eb.part_id);
    std::size_t bi = 0;
    while (bi < bodies.size() && bodies[bi].part_id != owner) ++bi;
    if (bi == bodies.size()) {
      bodies.emplace_back();
      bodies.back().part_id = owner;
    }
    for (int n : eb.connectivity) {
      if (body_of[n] >= 0 && body_of[n] != static_cast<int>(bi))
        throw InputError(
            "", "node " + std::to_string(model.node_ids[n]) + " belongs to rigid parts " +
                    std::to_string(bodies[body_of[n]].part_id) + " and " +
                    std::to_string(eb.part_id) + " (merge them with *CONSTRAINED_RIGID_BODIES)");
      body_of[n] = static_cast<int>(bi);
    }
  }
  for (const auto& en : model.extra_nodes) {  // nodes carried by a body without an element
    const Id owner = body_part(model, en.part_id);
    std::size_t bi = 0;
    while (bi < bodies.size() && bodies[bi].part_id != owner) ++bi;
    if (bi == bodies.size())
      throw InputError(
          "", "extra nodes: rigid part " + std::to_string(en.part_id) + " has no elements");
    for (int n : en.nodes) {
      if (body_of[n] >= 0 && body_of[n] != static_cast<int>(bi))
        throw InputError("", "extra node " + std::to_string(model.node_ids[n]) +
                                 " is already carried by rigid part " +
                                 std::to_string(bodies[body_of[n]].part_id));
      body_of[n] = static_cast<int>(bi);
    }
  }
  return body_of;
}

/// each rigid body's nodes, mass, centre and inertia (*PART_INERTIA where given, RB-9) and its
/// constraints (MAT_020 CMO, CON1, CON2); its nodes' dofs rigid
void Discretisation::make_bodies(const Model& model, const std::vector<int>& body_of) {
  const std::size_t nn = model.num_nodes();
  for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
    std::vector<int> nodes;
    for (std::size_t i = 0; i < nn; ++i)
      if (body_of[i] == static_cast<int>(bi)) nodes.push_back(static_cast<int>(i));
    const Id pid = bodies[bi].part_id;
    if (const Part* gp = model.find_part(pid); gp && gp->inertia)
      give_inertia(*gp, nodes, X, mass);  // *PART_INERTIA: its mass and centre (RB-9)
    bodies[bi] = rigid::make_rigid_body(pid, nodes, X, mass);
    if (const Part* gp = model.find_part(pid); gp && gp->inertia) {
      // ... and its inertia tensor, with the principal frame it defines (RB-9)
      rigid::RigidBody& b = bodies[bi];
      Eigen::SelfAdjointEigenSolver<Mat3> es(gp->inertia->inertia);
      b.inertia = es.eigenvalues();
      b.R = es.eigenvectors();
      if (b.R.determinant() < 0.0) b.R.col(2) *= -1.0;
      b.r.clear();
      for (int n : nodes)
        b.r.push_back(b.R.transpose() * (Vec3(X[3 * n], X[3 * n + 1], X[3 * n + 2]) - b.xc));
    }
    const auto& rm =
        std::get<RigidMaterial>(model.find_material(model.find_part(pid)->material_id)->law);
    if (rm.cmo == 1) {
      bodies[bi].fix_translation = constraint_code(rm.con1);  // CON1 / CON2 (MAT_020)
      bodies[bi].fix_rotation = constraint_code(rm.con2);
    }
    for (int n : nodes)
      for (int k = 0; k < 3; ++k) dof_kind[3 * n + k] = kRigid;
  }
}

/// the joints: one per discrete beam, both its nodes carried by rigid bodies (RB-5), its
/// MAT_067 curves (RB-8)
void Discretisation::make_joints(const Model& model, const std::vector<int>& body_of) {
  for (const auto& be : model.beams) {  // joints: both nodes carried by rigid bodies (RB-5)
    rigid::Joint j;
    j.beam_id = be.id;
    j.n1 = be.n1;
    j.n2 = be.n2;
    for (int n : {be.n1, be.n2})
      if (body_of[n] < 0)
        throw InputError("", "beam " + std::to_string(be.id) + ": node " +
                                 std::to_string(model.node_ids[n]) +
                                 " is not carried by a rigid body (make it an element node of a "
                                 "*MAT_RIGID part or a *CONSTRAINED_EXTRA_NODES node)");
    j.body1 = body_of[be.n1];
    j.body2 = body_of[be.n2];
    if (j.body1 == j.body2)
      throw InputError("", "beam " + std::to_string(be.id) + " joins rigid part " +
                               std::to_string(bodies[j.body1].part_id) + " to itself");
    j.law = std::get<LinearDiscreteBeam>(
        model.find_material(model.find_part(be.part_id)->material_id)->law);
    for (int k = 0; k < 6; ++k)  // MAT_067 curves (RB-8)
      if (j.law.curve[k]) {
        j.curve[k] = model.find_curve(j.law.curve[k]);
        if (!j.curve[k])
          throw InputError("", "beam " + std::to_string(be.id) + ": curve " +
                                   std::to_string(j.law.curve[k]) + " is not defined");
      }
    j.R1_0 = bodies[j.body1].R;
    j.R2_0 = bodies[j.body2].R;
    j.d0 = model.coords[be.n2] - model.coords[be.n1];
    joints.push_back(j);
  }
}

/// the SPC'd dofs fixed and the prescribed ones given their motion; neither on a rigid body's
/// node
void Discretisation::constrain_dofs(const Model& model, const std::vector<int>& body_of) {
  auto not_rigid = [&](int n, const std::string& what) {
    if (body_of[n] >= 0)
      throw InputError("", what + " on node " + std::to_string(model.node_ids[n]) +
                               " of rigid part " + std::to_string(bodies[body_of[n]].part_id) +
                               ": constrain a rigid body with MAT_RIGID CMO/CON1/CON2");
  };
  for (const auto& s : model.spcs)
    for (int n : s.nodes) {
      not_rigid(n, "SPC");
      for (int k = 0; k < 3; ++k)
        if (s.dof[k]) dof_kind[3 * n + k] = kFixed;
    }
  for (std::size_t q = 0; q < model.motions.size(); ++q)
    for (int n : model.motions[q].nodes) {
      not_rigid(n, "prescribed motion");
      dof_kind[3 * n + model.motions[q].dof - 1] = static_cast<int>(q);
    }
}

std::string inverted_message(const element::SolidBlock& b, long e, double J) {
  std::ostringstream o;
  o << "element " << b.ids[static_cast<std::size_t>(e)] << " (part " << b.part_id
    << ") inverted (det F = " << J << ")";
  return o.str();
}

std::vector<SetReaction> set_reactions(const Model& model, const std::vector<double>& react) {
  std::vector<SetReaction> out;
  for (const auto& spc : model.spcs) {
    SetReaction r{"spc", spc.set_id, Vec3::Zero()};
    for (int n : spc.nodes)
      for (int k = 0; k < 3; ++k)
        if (spc.dof[k]) r.force[k] += react[3 * static_cast<std::size_t>(n) + k];
    out.push_back(r);
  }
  for (const auto& pm : model.motions) {
    SetReaction r{"prescribed_motion", pm.set_id, Vec3::Zero()};
    for (int n : pm.nodes)
      r.force[pm.dof - 1] += react[3 * static_cast<std::size_t>(n) + pm.dof - 1];
    out.push_back(r);
  }
  return out;
}

}  // namespace seatfe::solve::detail
