#pragma once
// Colouring of element chunks for race-free, deterministic parallel assembly: chunks of
// consecutive elements (memory locality) get colours such that no two chunks of a colour share
// a node. Assembling colour by colour, every node receives its contributions in the same order
// for any thread count.
#include <vector>

#include "seatfe/element/solid_block.hpp"

namespace seatfe::element {

struct ChunkColouring {
  int chunk = 64;
  std::vector<std::vector<int>> colours;  ///< per colour, the first element of each chunk
};

/// Greedy colouring (at most 64 colours; throws InputError beyond).
ChunkColouring colour_chunks(const SolidBlock& b, std::size_t num_nodes, int chunk = 64);

}  // namespace seatfe::element
