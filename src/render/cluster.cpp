/*
 * cluster.cpp: the lone-process cluster (see cluster.h).
 */
#include "render/cluster.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/module.h"

namespace icr {
namespace {

class LocalCluster final : public Cluster {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  int first_failing_rank(bool failed) override { return failed ? 0 : -1; }
  void begin_tiles(size_t count) override {
    count_ = count;
    next_ = 0;
  }
  bool next_tile(size_t& index) override {
    if (next_ >= count_) return false;
    index = next_++;
    ++tiles_;
    return true;
  }
  void share_records(std::vector<std::vector<Record>>&) override {}
  void assemble(Film&) override {}
  std::vector<ExchangeStats> gather_stats(const ExchangeStats& mine) override { return {mine}; }
  ExchangeStats exchange_stats() const override {
    ExchangeStats s;
    s.tiles = tiles_;
    return s;
  }
  [[noreturn]] void abort(int code) override { std::exit(code); }

 private:
  size_t count_ = 0, next_ = 0;  // next_tile() calls never overlap (cluster.h): plain counters
  uint64_t tiles_ = 0;
};

// The number of processes mpirun (or another PMI launcher) started, 0 when none did.
int launched_processes() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) return std::max(1, std::atoi(value));
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK")) return 1;
  return 0;
}

}  // namespace

int processes_on_this_machine() {
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  return local ? std::max(1, std::atoi(local)) : 1;
}

std::unique_ptr<Cluster> make_local_cluster() { return std::make_unique<LocalCluster>(); }

std::unique_ptr<Cluster> join_cluster() {
  const int processes = launched_processes();
  if (processes == 0) return make_local_cluster();
  std::string error;
  const auto entry = reinterpret_cast<ClusterModuleEntry>(
      module_entry("libicrender_mpi.so", "icrender_mpi_cluster", "the MPI module", error));
  if (!entry) {
    if (processes == 1) return make_local_cluster();  // a lone rank needs no MPI
    fail("started by mpirun as one of " + std::to_string(processes) + " processes, but " + error +
         " (build icrender with libopenmpi-dev installed)");
  }
  Cluster* cluster = entry(kClusterModuleVersion, &error);
  if (!cluster) fail("MPI: " + error);
  return std::unique_ptr<Cluster>(cluster);
}

}  // namespace icr
