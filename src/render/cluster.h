/*
 * cluster.h: the processes one render is shared among. A lone process is rank 0 of 1
 * (make_local_cluster); under mpirun the MPI module (src/mpi, libicrender_mpi.so, loaded only
 * when the process was started by mpirun: see cli/) gives one rank per process.
 *
 * What travels between ranks, per pass of a frame: tile indices (handed out one at a time from
 * one shared counter, so a slow rank takes fewer), the records each rank made in the pass
 * (gathered by every rank, grouped by tile), and at the end of the frame the film (summed onto
 * rank 0: each rank's film holds its own tiles and is black elsewhere, so the sum is exact).
 * Ranks are assumed to run the same build on the same kind of CPU (records travel as
 * bytes).
 *
 * Collective calls must be made by every rank in the same order. next_tile() may be called
 * from any thread, but never by two at once.
 */
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cache/record.h"
#include "film/film.h"

namespace icr {

// What one rank sent, received and waited for.
struct ExchangeStats {
  int rank = 0;
  uint64_t tiles = 0;              // tiles this rank rendered (all passes, all frames)
  uint64_t records_computed = 0;   // filled in by the renderer
  uint64_t records_received = 0;   // records of other ranks
  uint64_t bytes_sent = 0;         // records, tile claims and the film
  double mpi_s = 0;                // wall time inside MPI calls
};

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }

  // Collective: the lowest rank on which `failed` is true, or -1 (a rank that failed to load
  // tells the others, and only one rank reports).
  virtual int first_failing_rank(bool failed) = 0;
  // Collective: starts handing out tiles 0 .. count-1; next_tile() gives each to exactly one rank.
  virtual void begin_tiles(size_t count) = 0;
  // This rank's next tile; false once all are taken.
  virtual bool next_tile(size_t& index) = 0;
  // Collective: on entry by_tile[i] holds this rank's records of tile i (empty for tiles it did
  // not render); on return it holds every rank's, in each tile's creation order.
  virtual void share_records(std::vector<std::vector<Record>>& by_tile) = 0;
  // Collective: rank 0's film becomes the sum of every rank's.
  virtual void assemble(Film& film) = 0;
  // Collective: every rank's statistics, by rank, at rank 0 (the other ranks get their own).
  virtual std::vector<ExchangeStats> gather_stats(const ExchangeStats& mine) = 0;
  // This rank's exchange counters so far (records_computed left 0).
  virtual ExchangeStats exchange_stats() const = 0;
  // Ends every rank's process at once with `code` (after a fatal error on this rank).
  [[noreturn]] virtual void abort(int code) = 0;
};

// The processes mpirun started on this node (OMPI_COMM_WORLD_LOCAL_SIZE), this one among
// them; 1 when no launcher says.
int processes_on_this_machine();

// Rank 0 of 1: every collective is a no-op.
std::unique_ptr<Cluster> make_local_cluster();

// This process's place: a rank of the MPI module's cluster when mpirun started the process
// (OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK is set), else make_local_cluster(). Throws
// InputError when mpirun started several processes and the MPI module is missing or fails.
std::unique_ptr<Cluster> join_cluster();

// The MPI module's entry point and its version (a module of another build is refused).
constexpr int kClusterModuleVersion = 1;
using ClusterModuleEntry = Cluster* (*)(int version, std::string* error);

}  // namespace icr
