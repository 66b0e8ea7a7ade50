// ProcessGroup over MPI_COMM_WORLD: agreement by allreduce, results by one Gatherv of bytes.
#include "mpi/mpi_process_group.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>

#include <mpi.h>

namespace tessera::mpi {
namespace {

class MpiProcessGroup final : public cli::ProcessGroup {
 public:
  MpiProcessGroup() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    local_size_ = local ? std::max(1, std::atoi(local)) : 1;
  }
  ~MpiProcessGroup() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_; }

  Status agree(const Status& mine) override {
    agreed_ = true;
    int failed = mine.ok() ? 0 : 1, any = 0;
    MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (!any) return Status::success();
    failed_ = true;
    // Rank 0 learns each failure: its code in the first byte, then its message.
    std::string note;
    if (failed) note.append(1, char(mine.code)).append(mine.message);
    const std::vector<std::string> notes = gather(note);
    if (rank_ != 0) return Status::error(StatusCode::internal, "");
    for (int r = 0; r < size_; ++r)
      if (!notes[std::size_t(r)].empty()) {
        std::string message = notes[std::size_t(r)].substr(1);
        message.append(" (rank ").append(std::to_string(r)).append(" of ").append(std::to_string(size_)).append(")");
        return Status::error(StatusCode(notes[std::size_t(r)][0]), message);
      }
    return Status::error(StatusCode::internal, "a rank failed without a message");
  }

  std::vector<std::string> gather(const std::string& mine) override {
    // Every rank learns every size first, so all refuse together when one is beyond an int count.
    const int count = mine.size() > std::size_t(INT_MAX) ? -1 : int(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(size_));
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<int> displs(static_cast<std::size_t>(size_), 0);
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      if (counts[std::size_t(r)] < 0 || total > INT_MAX - (long long)std::max(counts[std::size_t(r)], 0)) {
        if (rank_ != 0) throw cli::FailedElsewhere{};
        throw Error(StatusCode::unsupported, "a rank's results exceed 2 GiB, more than one MPI gather carries; use more ranks");
      }
      displs[std::size_t(r)] = int(total);
      total += counts[std::size_t(r)];
    }
    std::string all(rank_ == 0 ? std::size_t(total) : 0, '\0');
    MPI_Gatherv(mine.data(), count, MPI_CHAR, all.data(), counts.data(), displs.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
    std::vector<std::string> out;
    if (rank_ == 0)
      for (int r = 0; r < size_; ++r) out.push_back(all.substr(std::size_t(displs[std::size_t(r)]), std::size_t(counts[std::size_t(r)])));
    return out;
  }

  bool all_ok(bool mine) override {
    int ok = mine ? 1 : 0, all = 0;
    MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all == 1;
  }

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

// Launchers set these in every process they start: OpenMPI's mpirun, PMIx-based ones (srun).
bool launched_by_mpi() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_SIZE"); }

}  // namespace

std::unique_ptr<cli::ProcessGroup> join_if_launched(int& argc, char**& argv) {
  if (!launched_by_mpi()) return nullptr;
  MPI_Init(&argc, &argv);
  return std::make_unique<MpiProcessGroup>();
}

}  // namespace tessera::mpi
