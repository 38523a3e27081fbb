#pragma once
// The processes of an MPI job (mpirun -np N auvplan ...), the only part of auvplan that knows MPI: started by an MPI
// launcher, every process runs the same command, the Monte Carlos spread their runs over the ranks
// (sim::MonteCarloConfig::ranks), and rank 0 alone prints and writes files. Started plainly, MPI is not initialised
// and nothing changes. Built without MPI (AUVPLAN_WITH_MPI=OFF), a launch by mpirun of more than one process is
// refused: each would fly every run and write the same files.
#include "sim/rank_group.hpp"

namespace auvplan::cli {

class MpiSession {
 public:
  // Initialises MPI when the environment says an MPI launcher started the process; ranks other than 0 have their
  // stdout and stderr sent to /dev/null. Throws model::InputError when launched so without MPI built in.
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // The closing exchange (ranks still inside a Monte Carlo are told that this one has finished, so none waits for
  // ever), then MPI_Finalize. Returns `status`.
  int finish(int status);
};

// The ranks of this job, or null when not started by an MPI launcher (or a job of one process).
sim::RankGroup* process_ranks();

// Whether this process writes the outputs: rank 0, or a process not under MPI.
bool writes_outputs();

// The worker threads per process for a --threads of `requested` (0: all cores): under MPI, 0 means the cores
// divided among the ranks on this node.
unsigned threads_per_process(unsigned requested);

}  // namespace auvplan::cli
