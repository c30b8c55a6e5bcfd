#include "sweep_mpi.hpp"

#include <cstdlib>

#if SEATFE_HAVE_MPI
#include <mpi.h>
#endif

namespace seatfe::cli {

#if SEATFE_HAVE_MPI
struct SweepRanks::Counter {
  MPI_Win win = MPI_WIN_NULL;
  long* value = nullptr;
};

namespace {
bool launched_by_mpirun() {  // Open MPI, MPICH and PMIx launchers set these
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}
}  // namespace

SweepRanks::SweepRanks() {
  if (!launched_by_mpirun()) return;
  int provided = 0;  // OpenMP threads inside a case, MPI calls from the main thread only
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

SweepRanks::~SweepRanks() {
  if (!mpi_) return;
  if (counter_) MPI_Win_free(&counter_->win);
  MPI_Finalize();
}

bool SweepRanks::built_with_mpi() { return true; }

study::NextCase SweepRanks::cases(std::size_t count) {
  if (!distributed()) return study::all_cases_in_order(count);
  counter_ = std::make_unique<Counter>();
  MPI_Win_allocate(rank_ == 0 ? static_cast<MPI_Aint>(sizeof(long)) : 0, sizeof(long),
                   MPI_INFO_NULL, MPI_COMM_WORLD, &counter_->value, &counter_->win);
  if (rank_ == 0) {
    MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, counter_->win);
    *counter_->value = 0;
    MPI_Win_unlock(0, counter_->win);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win win = counter_->win;
  return [win, count]() -> std::optional<std::size_t> {
    const long one = 1;
    long got = 0;
    MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win);
    MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, win);  // atomic: the next free case
    MPI_Win_unlock(0, win);
    if (got < 0 || static_cast<std::size_t>(got) >= count) return std::nullopt;
    return static_cast<std::size_t>(got);
  };
}

int SweepRanks::all_done(int code) {
  if (!mpi_) return code;
  int worst = code;
  MPI_Allreduce(&code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return worst;
}
long SweepRanks::sum(long n) {
  if (!mpi_) return n;
  long total = n;
  MPI_Allreduce(&n, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}
#else
struct SweepRanks::Counter {};
long SweepRanks::sum(long n) { return n; }
SweepRanks::SweepRanks() = default;
SweepRanks::~SweepRanks() = default;
bool SweepRanks::built_with_mpi() { return false; }
study::NextCase SweepRanks::cases(std::size_t count) { return study::all_cases_in_order(count); }
int SweepRanks::all_done(int code) { return code; }
#endif

}  // namespace seatfe::cli
