#include "planner/cli/mpi_ranks.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "model/error.hpp"

#if AUVPLAN_WITH_MPI
#include <mpi.h>
#endif

namespace auvplan::cli {

namespace {

// Set by Open MPI's mpirun, by PMIx launchers (srun --mpi=pmix) and by PMI-1/2 ones (MPICH's, srun --mpi=pmi2).
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

#if AUVPLAN_WITH_MPI

// Ranks other than 0 print nothing: every rank runs the same command and rank 0 reports it.
void silence_output() {
  std::fflush(stdout);
  std::fflush(stderr);
  const int null = ::open("/dev/null", O_WRONLY);
  if (null < 0) return;
  ::dup2(null, STDOUT_FILENO);
  ::dup2(null, STDERR_FILENO);
  ::close(null);
}

constexpr char kFinished = 'E';  // the closing exchange's bytes; a Monte Carlo's share starts otherwise

class MpiRanks final : public sim::RankGroup {
 public:
  MpiRanks() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &node_size_);
    MPI_Comm_free(&node);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int node_size() const { return node_size_; }

  std::vector<std::string> all_gather(const std::string& mine) override {
    const int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(size_));
    MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size(), 0);
    for (std::size_t r = 1; r < lengths.size(); ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
    std::string all(static_cast<std::size_t>(offsets.back() + lengths.back()), '\0');
    MPI_Allgatherv(mine.data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (std::size_t r = 0; r < lengths.size(); ++r)
      out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
    return out;
  }

  // Every rank that has finished sends kFinished until all have: a rank still in a Monte Carlo gets it instead of a
  // share, throws (sim/monte_carlo.cpp) and finishes too. Rank 0 says so when the ranks did not agree.
  void close() {
    bool agreed = true;
    for (;;) {
      const auto all = all_gather(std::string(1, kFinished));
      const bool finished = std::all_of(all.begin(), all.end(), [](const std::string& s) { return s.size() == 1; });
      if (finished) break;
      agreed = false;
    }
    if (!agreed && rank_ == 0)
      std::cerr << "auvplan: error: the ranks did not run the same Monte Carlos (see the error above)\n";
  }

 private:
  int rank_ = 0;
  int size_ = 1;
  int node_size_ = 1;
};

std::unique_ptr<MpiRanks> world;

#else

int launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  return 1;
}

#endif

}  // namespace

MpiSession::MpiSession() {
  if (!launched_by_mpi()) return;
#if AUVPLAN_WITH_MPI
  int provided = 0;
  // Only the main thread calls MPI, between the Monte Carlos' worker threads.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  world = std::make_unique<MpiRanks>();
  if (world->rank() != 0) silence_output();
#else
  if (launched_size() > 1) {
    throw model::InputError(
        "this auvplan was built without MPI (AUVPLAN_WITH_MPI=OFF): under mpirun each process would fly every run; "
        "run it without mpirun, or rebuild with MPI");
  }
#endif
}

MpiSession::~MpiSession() {
#if AUVPLAN_WITH_MPI
  if (world) {  // finish() was not reached (an exception left main)
    world.reset();
    MPI_Finalize();
  }
#endif
}

int MpiSession::finish(int status) {
#if AUVPLAN_WITH_MPI
  if (world) {
    world->close();
    world.reset();
    MPI_Finalize();
  }
#endif
  return status;
}

sim::RankGroup* process_ranks() {
#if AUVPLAN_WITH_MPI
  if (world && world->size() > 1) return world.get();
#endif
  return nullptr;
}

bool writes_outputs() {
#if AUVPLAN_WITH_MPI
  if (world) return world->rank() == 0;
#endif
  return true;
}

unsigned threads_per_process(unsigned requested) {
  if (requested > 0) return requested;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
#if AUVPLAN_WITH_MPI
  if (world) return std::max(1u, cores / static_cast<unsigned>(std::max(1, world->node_size())));
#endif
  return cores;
}

}  // namespace auvplan::cli
