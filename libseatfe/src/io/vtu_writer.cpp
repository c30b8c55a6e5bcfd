#include "seatfe/io/vtu_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "seatfe/core/error.hpp"

namespace seatfe::io {

namespace {
void open_check(std::ofstream& f, const std::string& path) {
  if (!f) throw InputError(path, "cannot open the file for writing");
}
}  // namespace

void write_vtu(const std::string& path, const Model& m, const VtuFields& fl) {
  std::ostringstream o;
  o.precision(9);
  const std::size_t nn = m.num_nodes(), ne = m.num_elements(), ns = m.shells.size();
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
    << nn << "\" NumberOfCells=\"" << ne + ns << "\">\n<Points>\n"
    << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& x : m.coords) o << x.x() << " " << x.y() << " " << x.z() << "\n";
  o << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
       "format=\"ascii\">\n";
  for (const auto& b : m.blocks) {
    for (std::size_t k = 0; k < b.connectivity.size(); ++k)
      o << b.connectivity[k] << ((k + 1) % nodes_per_element(b.type) ? " " : "\n");
  }
  for (const auto& se : m.shells) {  // membranes after the solids
    for (int q = 0; q < se.nn; ++q) o << se.nodes[q] << (q + 1 < se.nn ? " " : "\n");
  }
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long off = 0;
  for (const auto& b : m.blocks)
    for (std::size_t e = 0; e < b.size(); ++e) o << (off += nodes_per_element(b.type)) << "\n";
  for (const auto& se : m.shells) o << (off += se.nn) << "\n";
  o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const auto& b : m.blocks)
    for (std::size_t e = 0; e < b.size(); ++e) o << (b.type == ElementType::Tet4 ? 10 : 12) << "\n";
  for (const auto& se : m.shells) o << (se.nn == 3 ? 5 : 9) << "\n";  // VTK triangle, quad
  o << "</DataArray>\n</Cells>\n<PointData Vectors=\"displacement\">\n";
  o << "<DataArray type=\"Int64\" Name=\"node_id\" format=\"ascii\">\n";
  for (Id id : m.node_ids) o << id << "\n";
  o << "</DataArray>\n";
  auto vec = [&](const char* name, const std::vector<double>* v) {
    if (!v) return;
    o << "<DataArray type=\"Float64\" Name=\"" << name
      << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < nn; ++i)
      o << (*v)[3 * i] << " " << (*v)[3 * i + 1] << " " << (*v)[3 * i + 2] << "\n";
    o << "</DataArray>\n";
  };
  vec("displacement", fl.displacement);
  vec("velocity", fl.velocity);
  vec("contact_force", fl.contact_force);
  if (fl.contact_pressure) {
    o << "<DataArray type=\"Float64\" Name=\"contact_pressure\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < nn; ++i) o << (*fl.contact_pressure)[i] << "\n";
    o << "</DataArray>\n";
  }
  o << "</PointData>\n<CellData>\n<DataArray type=\"Int64\" Name=\"element_id\" "
       "format=\"ascii\">\n";
  for (const auto& b : m.blocks)
    for (Id id : b.element_ids) o << id << "\n";
  for (const auto& se : m.shells) o << se.id << "\n";
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"part_id\" format=\"ascii\">\n";
  for (const auto& b : m.blocks)
    for (std::size_t e = 0; e < b.size(); ++e) o << b.part_id << "\n";
  for (const auto& se : m.shells) o << se.part_id << "\n";
  o << "</DataArray>\n";
  if (fl.stress) {
    // solids first, then shells; a stress list of the solids only leaves the shells at zero
    std::vector<double> s = *fl.stress;
    s.resize(6 * (ne + ns), 0.0);
    o << "<DataArray type=\"Float64\" Name=\"cauchy_stress\" NumberOfComponents=\"6\" "
         "format=\"ascii\">\n";
    for (std::size_t e = 0; e < ne + ns; ++e)
      o << s[6 * e] << " " << s[6 * e + 1] << " " << s[6 * e + 2] << " " << s[6 * e + 3] << " "
        << s[6 * e + 4] << " " << s[6 * e + 5] << "\n";
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"von_mises\" format=\"ascii\">\n";
    for (std::size_t e = 0; e < ne + ns; ++e) {
      const double* q = &s[6 * e];
      // sigma_vm = sqrt(1/2 [(s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2] + 3 (t12^2 + t23^2 + t31^2))
      const double vm =
          std::sqrt(0.5 * ((q[0] - q[1]) * (q[0] - q[1]) + (q[1] - q[2]) * (q[1] - q[2]) +
                           (q[2] - q[0]) * (q[2] - q[0])) +
                    3.0 * (q[3] * q[3] + q[4] * q[4] + q[5] * q[5]));
      o << vm << "\n";
    }
    o << "</DataArray>\n";
  }
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  std::ofstream f(path, std::ios::binary);
  open_check(f, path);
  f << o.str();
  if (!f) throw InputError(path, "write failed");
}

void PvdWriter::add(double time, const std::string& vtu_name) {
  steps_.emplace_back(time, vtu_name);
}

void PvdWriter::write() const {
  std::ofstream f(path_, std::ios::binary);
  open_check(f, path_);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  f.precision(12);
  for (const auto& [t, name] : steps_)
    f << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << name << "\"/>\n";
  f << "</Collection>\n</VTKFile>\n";
  if (!f) throw InputError(path_, "write failed");
}

}  // namespace seatfe::io
