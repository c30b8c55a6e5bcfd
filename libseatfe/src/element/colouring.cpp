#include "seatfe/element/colouring.hpp"

#include <algorithm>
#include <cstdint>

#include "seatfe/core/error.hpp"

namespace seatfe::element {

ChunkColouring colour_chunks(const SolidBlock& b, std::size_t num_nodes, int chunk) {
  ChunkColouring c;
  c.chunk = chunk;
  std::vector<std::uint64_t> used(num_nodes, 0);
  const std::size_t ch = static_cast<std::size_t>(chunk);
  for (std::size_t e0 = 0; e0 < b.size(); e0 += ch) {
    const std::size_t e1 = std::min(b.size(), e0 + ch);
    std::uint64_t mask = 0;
    for (std::size_t q = e0 * b.npe; q < e1 * b.npe; ++q) mask |= used[b.conn[q]];
    int col = 0;
    while (col < 64 && (mask >> col & 1u)) ++col;
    if (col == 64)
      throw InputError("", "part " + std::to_string(b.part_id) +
                               ": element colouring needs more than 64 colours");
    if (col >= static_cast<int>(c.colours.size())) c.colours.resize(col + 1);
    c.colours[col].push_back(static_cast<int>(e0));
    for (std::size_t q = e0 * b.npe; q < e1 * b.npe; ++q)
      used[b.conn[q]] |= std::uint64_t{1} << col;
  }
  return c;
}

}  // namespace seatfe::element
