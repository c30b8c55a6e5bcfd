#pragma once
// VTK XML unstructured grid (.vtu) and ParaView collection (.pvd) writers.
#include <string>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe::io {

/// Point and cell fields of one output state. Any pointer may be null.
struct VtuFields {
  const std::vector<double>* displacement = nullptr;  ///< 3 per node
  const std::vector<double>* velocity = nullptr;      ///< 3 per node
  const std::vector<double>* stress = nullptr;  ///< 6 per element (xx yy zz xy yz zx), block order
  const std::vector<double>* contact_force = nullptr;     ///< 3 per node, N (all interfaces)
  const std::vector<double>* contact_pressure = nullptr;  ///< 1 per node, MPa
};

/// How the arrays are stored (VTK XML file formats): ASCII text; appended raw binary (the
/// default: on the default seated body 0.07 s and 23.9 MB a state against ASCII's 0.58 s and
/// 30.1 MB, bench/README.md); appended and compressed with zlib (vtkZLibDataCompressor, 1 MiB
/// blocks: 12.5 MB, 0.35 s). ParaView reads all three.
enum class VtuEncoding { Ascii, Binary, Compressed };

/// Writes the reference mesh with its fields; throws InputError if the file cannot be written.
void write_vtu(const std::string& path, const Model& model, const VtuFields& fields,
               VtuEncoding encoding = VtuEncoding::Binary);

/// Collects time steps and writes a .pvd that points at the .vtu files (relative names).
class PvdWriter {
 public:
  explicit PvdWriter(std::string path) : path_(std::move(path)) {}
  void add(double time, const std::string& vtu_name);
  void write() const;
  std::size_t size() const { return steps_.size(); }

 private:
  std::string path_;
  std::vector<std::pair<double, std::string>> steps_;
};

}  // namespace seatfe::io
