#pragma once
// The processes one Monte Carlo is spread over, e.g. the ranks of an MPI job (planner/cli/mpi_ranks.cpp): sim knows
// only this interface, so it builds and runs without MPI. Each process flies its share of the runs and the shares are
// exchanged so that every process holds all the results (monte_carlo.cpp, run_exchange.hpp).
#include <string>
#include <vector>

namespace auvplan::sim {

class RankGroup {
 public:
  virtual ~RankGroup() = default;
  virtual int rank() const = 0;  // 0 .. size() - 1; rank 0 writes the outputs
  virtual int size() const = 0;
  // Every process's bytes, in rank order, given to every process. Collective: every process calls it, the same
  // number of times, from one thread.
  virtual std::vector<std::string> all_gather(const std::string& mine) = 0;
};

}  // namespace auvplan::sim
