#pragma once
// The distribution of `seatfe sweep` over MPI ranks (the project's only MPI code): under
// mpirun every rank takes the next case that nobody has taken from a counter held by rank 0
// (one-sided MPI_Fetch_and_op), so cases of different cost keep every rank busy. Without MPI
// in the build, or started without mpirun, one process runs every case.
#include <cstddef>
#include <memory>

#include "seatfe/study/sweep.hpp"

namespace seatfe::cli {

class SweepRanks {
 public:
  SweepRanks();   ///< MPI_Init where the build has MPI and mpirun started the process
  ~SweepRanks();  ///< MPI_Finalize
  SweepRanks(const SweepRanks&) = delete;
  SweepRanks& operator=(const SweepRanks&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }
  static bool built_with_mpi();
  /// The cases 0..count-1, each to exactly one rank.
  study::NextCase cases(std::size_t count);
  /// Waits for every rank; returns the largest of their codes.
  int all_done(int code);
  /// The sum over the ranks (each rank's count of the cases it ran).
  long sum(long n);

 private:
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
  struct Counter;
  std::unique_ptr<Counter> counter_;
};

}  // namespace seatfe::cli
