#pragma once
// The processes that run one command together: the ranks of an mpirun job. A command that can
// split its work (mol pathlines: frame blocks) asks process_group(); an ordinary run has none.
// The MPI implementation lives in the tessera executable only (src/mpi/), so no library and no
// test binary links MPI.
#include <exception>
#include <string>
#include <vector>

#include "tessera/core/status.hpp"

namespace tessera::cli {

class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual int local_size() const = 0;  // ranks on this machine (they share its cores)
  /// Collective: every rank says how it fared. Ok when all are; otherwise on rank 0 the failure of
  /// the lowest failing rank (its message naming the rank), elsewhere an error without a message.
  virtual Status agree(const Status& mine) = 0;
  /// Collective: rank 0 receives every rank's bytes in rank order; the others an empty vector.
  virtual std::vector<std::string> gather(const std::string& mine) = 0;
  /// Collective: true when every rank passes true.
  virtual bool all_ok(bool mine) = 0;

  bool agreed() const { return agreed_; }           // agree() was called
  bool agreement_failed() const { return failed_; }  // ... and some rank had failed

 protected:
  bool agreed_ = false, failed_ = false;
};

/// The group this process belongs to, or null (one process).
ProcessGroup* process_group();
void set_process_group(ProcessGroup* group);

/// Thrown on ranks other than 0 when another rank failed: rank 0 says why, this one exits 1 quietly.
struct FailedElsewhere {};

/// Runs a command body on every rank of group g (or just runs it when g is null) so that an error
/// on any rank gives one message, on rank 0, and a non-zero exit on every rank, never a hang:
/// every path through here makes the same collective calls (agree; then, after a good agreement,
/// the body's gather and one all_ok), and a rank that fails before the ranks agree joins the
/// agreement from here.
template <class Body>
void run_on_ranks(ProcessGroup* g, int& exit_code, Body body) {
  if (!g || g->size() <= 1) return body();
  std::exception_ptr error;
  Status mine;
  bool elsewhere = false;
  try {
    body();
  } catch (const FailedElsewhere&) {
    elsewhere = true;
  } catch (...) {
    error = std::current_exception();
    mine = current_exception_status();
  }
  if (!g->agreed()) {
    const Status all = g->agree(mine);
    if (all.ok()) return;
    if (g->rank() == 0) throw Error(all.code, all.message);
    exit_code = 1;
    return;
  }
  // After a good agreement only rank 0 went on (stitch, outputs): every rank learns how it ended.
  if (!g->agreement_failed() && g->all_ok(!error && !elsewhere)) return;
  if (error) std::rethrow_exception(error);
  exit_code = 1;
}

}  // namespace tessera::cli
