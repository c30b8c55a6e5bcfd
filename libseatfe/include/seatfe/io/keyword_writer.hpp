#pragma once
// Writes a Model as an LS-DYNA keyword deck (comma-separated cards, full precision), so that
// reading it back gives the same Model.
#include <iosfwd>
#include <string>

#include "seatfe/mesh/model.hpp"

namespace seatfe::io {

void write_keyword(const Model& model, std::ostream& out);
std::string write_keyword_string(const Model& model);
/// Throws InputError when the file cannot be written.
void write_keyword_file(const Model& model, const std::string& path);

}  // namespace seatfe::io
