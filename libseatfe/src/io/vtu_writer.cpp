#include "seatfe/io/vtu_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "seatfe/core/error.hpp"

namespace seatfe::io {

namespace {
void open_check(std::ofstream& f, const std::string& path) {
  if (!f) throw InputError(path, "cannot open the file for writing");
}
}  // namespace

namespace {

/// One data array of a .vtu file: its values as doubles, 64-bit integers or bytes.
struct VtuArray {
  enum class Type { Float64, Int64, UInt8 };
  VtuArray(std::string n, int c = 1, Type t = Type::Float64)
      : name(std::move(n)), components(c), type(t) {}
  std::string name;  ///< empty for the points
  int components = 1;
  Type type = Type::Float64;
  std::vector<double> f;
  std::vector<int64_t> i;
  std::vector<uint8_t> u;
  const char* type_name() const {
    return type == Type::Float64 ? "Float64" : type == Type::Int64 ? "Int64" : "UInt8";
  }
  /// The values' bytes as VTK stores them (little-endian, the machine's order on x86-64).
  std::string bytes() const {
    const char* p = type == Type::Float64 ? reinterpret_cast<const char*>(f.data())
                    : type == Type::Int64 ? reinterpret_cast<const char*>(i.data())
                                          : reinterpret_cast<const char*>(u.data());
    const std::size_t n = type == Type::Float64 ? 8 * f.size()
                          : type == Type::Int64 ? 8 * i.size()
                                                : u.size();
    return std::string(p, n);
  }
  void ascii(std::ostream& o) const {
    const std::size_t n = type == Type::Float64 ? f.size()
                          : type == Type::Int64 ? i.size()
                                                : u.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (type == Type::Float64)
        o << f[k];
      else if (type == Type::Int64)
        o << i[k];
      else
        o << int(u[k]);
      o << ((k + 1) % static_cast<std::size_t>(components) ? ' ' : '\n');
    }
  }
};

void put_u64(std::string& out, uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }

/// An appended array's block: raw, its byte count then its bytes; zlib, VTK's compressed
/// header (blocks, block size, last block's size, each block's compressed size) then the
/// blocks (VTK file formats, "Compressed Data"; header_type UInt64).
std::string appended_block(const std::string& raw, VtuEncoding enc) {
  std::string out;
  if (enc == VtuEncoding::Binary) {
    put_u64(out, raw.size());
    return out + raw;
  }
  constexpr std::size_t kBlock = 1 << 20;
  const std::size_t nb = raw.empty() ? 0 : (raw.size() + kBlock - 1) / kBlock;
  std::vector<std::string> blocks;
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t len = std::min(kBlock, raw.size() - b * kBlock);
    uLongf cap = compressBound(static_cast<uLong>(len));
    std::string c(cap, '\0');
    if (compress2(reinterpret_cast<Bytef*>(c.data()), &cap,
                  reinterpret_cast<const Bytef*>(raw.data() + b * kBlock), static_cast<uLong>(len),
                  1) != Z_OK)
      throw std::runtime_error("zlib could not compress a VTU array");
    c.resize(cap);
    blocks.push_back(std::move(c));
  }
  put_u64(out, nb);
  put_u64(out, kBlock);
  put_u64(out, nb == 0 ? 0 : raw.size() - (nb - 1) * kBlock);
  for (const auto& c : blocks) put_u64(out, c.size());
  for (const auto& c : blocks) out += c;
  return out;
}

/// The arrays of the mesh and the fields, in the file's order: points, the cells' three
/// arrays, point data, cell data.
struct VtuContent {
  std::vector<VtuArray> points, cells, point_data, cell_data;
};

VtuArray vector_field(const char* name, const std::vector<double>& v, std::size_t nn) {
  VtuArray a{name, 3};
  a.f.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(3 * nn));
  return a;
}

VtuContent vtu_content(const Model& m, const VtuFields& fl) {
  const std::size_t nn = m.num_nodes(), ne = m.num_elements(), ns = m.shells.size();
  VtuContent c;
  VtuArray pts{"", 3};
  for (const auto& x : m.coords) pts.f.insert(pts.f.end(), {x.x(), x.y(), x.z()});
  c.points.push_back(std::move(pts));
  VtuArray conn{"connectivity", 1, VtuArray::Type::Int64},
      offs{"offsets", 1, VtuArray::Type::Int64};
  VtuArray types{"types", 1, VtuArray::Type::UInt8};
  int64_t off = 0;
  for (const auto& b : m.blocks) {
    conn.i.insert(conn.i.end(), b.connectivity.begin(), b.connectivity.end());
    for (std::size_t e = 0; e < b.size(); ++e) {
      offs.i.push_back(off += nodes_per_element(b.type));
      types.u.push_back(b.type == ElementType::Tet4 ? 10 : 12);  // VTK tetra, hexahedron
    }
  }
  for (const auto& se : m.shells) {  // membranes after the solids
    conn.i.insert(conn.i.end(), se.nodes.begin(), se.nodes.begin() + se.nn);
    offs.i.push_back(off += se.nn);
    types.u.push_back(se.nn == 3 ? 5 : 9);  // VTK triangle, quad
  }
  c.cells = {std::move(conn), std::move(offs), std::move(types)};
  VtuArray ids{"node_id", 1, VtuArray::Type::Int64};
  ids.i.assign(m.node_ids.begin(), m.node_ids.end());
  c.point_data.push_back(std::move(ids));
  if (fl.displacement) c.point_data.push_back(vector_field("displacement", *fl.displacement, nn));
  if (fl.velocity) c.point_data.push_back(vector_field("velocity", *fl.velocity, nn));
  if (fl.contact_force)
    c.point_data.push_back(vector_field("contact_force", *fl.contact_force, nn));
  if (fl.contact_pressure) {
    VtuArray p{"contact_pressure", 1};
    p.f.assign(fl.contact_pressure->begin(), fl.contact_pressure->begin() + nn);
    c.point_data.push_back(std::move(p));
  }
  VtuArray eid{"element_id", 1, VtuArray::Type::Int64}, pid{"part_id", 1, VtuArray::Type::Int64};
  for (const auto& b : m.blocks) {
    eid.i.insert(eid.i.end(), b.element_ids.begin(), b.element_ids.end());
    pid.i.insert(pid.i.end(), b.size(), b.part_id);
  }
  for (const auto& se : m.shells) eid.i.push_back(se.id), pid.i.push_back(se.part_id);
  c.cell_data = {std::move(eid), std::move(pid)};
  if (fl.stress) {
    // solids first, then shells; a stress list of the solids only leaves the shells at zero
    VtuArray st{"cauchy_stress", 6}, vm{"von_mises", 1};
    st.f = *fl.stress;
    st.f.resize(6 * (ne + ns), 0.0);
    for (std::size_t e = 0; e < ne + ns; ++e) {
      const double* q = &st.f[6 * e];
      // sigma_vm = sqrt(1/2 [(s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2] + 3 (t12^2 + t23^2 + t31^2))
      vm.f.push_back(
          std::sqrt(0.5 * ((q[0] - q[1]) * (q[0] - q[1]) + (q[1] - q[2]) * (q[1] - q[2]) +
                           (q[2] - q[0]) * (q[2] - q[0])) +
                    3.0 * (q[3] * q[3] + q[4] * q[4] + q[5] * q[5])));
    }
    c.cell_data.push_back(std::move(st));
    c.cell_data.push_back(std::move(vm));
  }
  return c;
}

}  // namespace

void write_vtu(const std::string& path, const Model& m, const VtuFields& fl, VtuEncoding enc) {
  const VtuContent c = vtu_content(m, fl);
  std::ostringstream o;
  o.precision(9);
  std::string appended;
  auto put = [&](const VtuArray& a) {
    o << "<DataArray type=\"" << a.type_name() << "\"";
    if (!a.name.empty()) o << " Name=\"" << a.name << "\"";
    if (a.components > 1) o << " NumberOfComponents=\"" << a.components << "\"";
    if (enc == VtuEncoding::Ascii) {
      o << " format=\"ascii\">\n";
      a.ascii(o);
      o << "</DataArray>\n";
    } else {
      o << " format=\"appended\" offset=\"" << appended.size() << "\"/>\n";
      appended += appended_block(a.bytes(), enc);
    }
  };
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
       "byte_order=\"LittleEndian\" header_type=\"UInt64\""
    << (enc == VtuEncoding::Compressed ? " compressor=\"vtkZLibDataCompressor\"" : "")
    << ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << m.num_nodes() << "\" NumberOfCells=\""
    << m.num_elements() + m.shells.size() << "\">\n<Points>\n";
  for (const auto& a : c.points) put(a);
  o << "</Points>\n<Cells>\n";
  for (const auto& a : c.cells) put(a);
  o << "</Cells>\n<PointData Vectors=\"displacement\">\n";
  for (const auto& a : c.point_data) put(a);
  o << "</PointData>\n<CellData>\n";
  for (const auto& a : c.cell_data) put(a);
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n";
  if (enc != VtuEncoding::Ascii) o << "<AppendedData encoding=\"raw\">\n_";
  std::ofstream f(path, std::ios::binary);
  open_check(f, path);
  f << o.str();
  if (enc != VtuEncoding::Ascii) f << appended << "\n</AppendedData>\n";
  f << "</VTKFile>\n";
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
