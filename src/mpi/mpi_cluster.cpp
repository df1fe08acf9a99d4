/*
 * mpi_cluster.cpp: the MPI module (libicrender_mpi.so): render/cluster.h's Cluster over OpenMPI,
 * one rank per process, oneTBB threads inside each. The only code that links MPI; the CLI
 * dlopens it when the process was started by mpirun, so a lone process never loads MPI.
 *
 *   tiles    one 64-bit counter in a window on rank 0, taken with MPI_Fetch_and_op (the
 *            distributed form of the cache's XADD): a rank claims its next tile when it is free
 *   records  MPI_Allgatherv at each pass's end: (tile, record) pairs as bytes
 *   film     MPI_Reduce (sum) onto rank 0
 *
 * MPI runs at MPI_THREAD_SERIALIZED: next_tile() is called from whichever TBB thread runs the
 * pipeline's serial stage, never by two at once; the collectives run on the calling thread.
 */
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "render/cluster.h"

namespace icr {
namespace {

// One record on the wire, with the tile it was made in.
struct WireRecord {
  uint64_t tile;
  Record record;
};

class MpiCluster final : public Cluster {
 public:
  explicit MpiCluster(int rank, int size) : rank_(rank), size_(size) {
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    void* base = nullptr;
    MPI_Win_allocate(rank_ == 0 ? MPI_Aint(sizeof(uint64_t)) : 0, sizeof(uint64_t), MPI_INFO_NULL, comm_, &base,
                     &counter_);
    if (rank_ == 0) std::memset(base, 0, sizeof(uint64_t));
    MPI_Win_lock_all(MPI_MODE_NOCHECK, counter_);
    MPI_Barrier(comm_);
  }

  ~MpiCluster() override {
    MPI_Win_unlock_all(counter_);
    MPI_Win_free(&counter_);
    MPI_Comm_free(&comm_);
    MPI_Finalize();
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  int first_failing_rank(bool failed) override {
    const Timed timed(stats_);
    int mine = failed ? rank_ : size_, first = size_;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm_);
    return first < size_ ? first : -1;
  }

  void begin_tiles(size_t count) override {
    const Timed timed(stats_);
    // Every rank's claims of the previous hand-out are complete (each ended with a failed
    // claim, flushed), so rank 0 may reset the counter before the barrier releases anyone.
    MPI_Barrier(comm_);
    if (rank_ == 0) {
      const uint64_t zero = 0;
      MPI_Accumulate(&zero, 1, MPI_UINT64_T, 0, 0, 1, MPI_UINT64_T, MPI_REPLACE, counter_);
      MPI_Win_flush(0, counter_);
    }
    count_ = count;
    MPI_Barrier(comm_);
  }

  bool next_tile(size_t& index) override {
    const Timed timed(stats_);
    const uint64_t one = 1;
    uint64_t taken = 0;
    MPI_Fetch_and_op(&one, &taken, MPI_UINT64_T, 0, 0, MPI_SUM, counter_);
    MPI_Win_flush(0, counter_);
    stats_.bytes_sent += sizeof one;
    if (taken >= count_) return false;
    index = size_t(taken);
    ++stats_.tiles;
    return true;
  }

  void share_records(std::vector<std::vector<Record>>& by_tile) override {
    const Timed timed(stats_);
    std::vector<WireRecord> mine;
    for (size_t tile = 0; tile < by_tile.size(); ++tile)
      for (const Record& r : by_tile[tile]) mine.push_back({tile, r});
    const int my_bytes = int(mine.size() * sizeof(WireRecord));
    std::vector<int> bytes(size_t(size_), 0), offsets(size_t(size_), 0);
    MPI_Allgather(&my_bytes, 1, MPI_INT, bytes.data(), 1, MPI_INT, comm_);
    size_t total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[size_t(r)] = int(total);
      total += size_t(bytes[size_t(r)]);
    }
    std::vector<WireRecord> all(total / sizeof(WireRecord));
    MPI_Allgatherv(mine.data(), my_bytes, MPI_BYTE, all.data(), bytes.data(), offsets.data(), MPI_BYTE, comm_);
    stats_.bytes_sent += uint64_t(my_bytes) * uint64_t(size_ - 1);
    // Each tile has one owner, so appending the other ranks' records keeps every tile's
    // creation order.
    for (int r = 0; r < size_; ++r) {
      if (r == rank_) continue;
      const size_t first = size_t(offsets[size_t(r)]) / sizeof(WireRecord);
      const size_t n = size_t(bytes[size_t(r)]) / sizeof(WireRecord);
      for (size_t i = first; i < first + n; ++i) by_tile[all[i].tile].push_back(all[i].record);
      stats_.records_received += n;
    }
  }

  void assemble(Film& film) override {
    const Timed timed(stats_);
    const int floats = int(film.pixels.size() * 3);
    float* data = &film.pixels.data()->x;
    if (rank_ == 0) {
      MPI_Reduce(MPI_IN_PLACE, data, floats, MPI_FLOAT, MPI_SUM, 0, comm_);
    } else {
      MPI_Reduce(data, nullptr, floats, MPI_FLOAT, MPI_SUM, 0, comm_);
      stats_.bytes_sent += uint64_t(floats) * sizeof(float);
    }
  }

  std::vector<ExchangeStats> gather_stats(const ExchangeStats& mine) override {
    std::vector<ExchangeStats> all(rank_ == 0 ? size_t(size_) : 1);
    MPI_Gather(&mine, int(sizeof mine), MPI_BYTE, all.data(), int(sizeof mine), MPI_BYTE, 0, comm_);
    if (rank_ != 0) all[0] = mine;
    return all;
  }

  ExchangeStats exchange_stats() const override { return stats_; }

  [[noreturn]] void abort(int code) override {
    MPI_Abort(comm_, code);
    std::_Exit(code);  // MPI_Abort does not return; the compiler cannot know
  }

 private:
  // Adds the wall time of one MPI call to mpi_s.
  struct Timed {
    explicit Timed(ExchangeStats& s) : stats(s), start(std::chrono::steady_clock::now()) {}
    ~Timed() { stats.mpi_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
    ExchangeStats& stats;
    std::chrono::steady_clock::time_point start;
  };

  int rank_ = 0, size_ = 1;
  MPI_Comm comm_ = MPI_COMM_NULL;
  MPI_Win counter_ = MPI_WIN_NULL;
  size_t count_ = 0;
  ExchangeStats stats_;
};

}  // namespace
}  // namespace icr

// Initialises MPI and returns this process's rank; null with `error` set when MPI cannot start
// or lacks the thread support the renderer needs.
extern "C" icr::Cluster* icrender_mpi_cluster(int version, std::string* error) {
  if (version != icr::kClusterModuleVersion) {
    *error = "the MPI module libicrender_mpi.so is from another icrender build";
    return nullptr;
  }
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    *error = "MPI_Init_thread failed";
    return nullptr;
  }
  if (provided < MPI_THREAD_SERIALIZED) {
    *error = "this MPI library does not provide MPI_THREAD_SERIALIZED";
    MPI_Finalize();
    return nullptr;
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return new icr::MpiCluster(rank, size);
}
