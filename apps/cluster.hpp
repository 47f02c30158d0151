// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Runs over MPI ranks (docs/cluster.md): `mpirun -np P seabem run DECK`. Every rank reads the deck
/// and builds the same solver; rank 0 runs the deck as a serial run does (the only rank that writes
/// files, takes OUTD's lock and prints) and hands the frequencies (encounter frequencies at speed)
/// of each solve to the ranks, problem k to rank k mod P; the other ranks solve what they are sent
/// and send the results back (io::result_message: exact doubles), so that the files are those of a
/// serial run. MPI is initialised only when the process was started by mpirun (OMPI_COMM_WORLD_SIZE
/// or PMI_SIZE set): a plain `seabem` never touches it.
#include <functional>
#include <vector>

#include "seabem/solver/solver.hpp"

namespace seabem::app {

/// The process's MPI session (MPI_Init in the constructor under mpirun, MPI_Finalize in the
/// destructor); one, made by main().
class ClusterSession {
 public:
  ClusterSession(int& argc, char**& argv);
  ~ClusterSession();
  ClusterSession(const ClusterSession&) = delete;
  ClusterSession& operator=(const ClusterSession&) = delete;
};

/// This process's rank and the number of ranks (0 and 1 without MPI).
int cluster_rank();
int cluster_size();

/// Rank 0's side: solves the problems in order over the ranks and calls done(k, result) for k = 0,
/// 1, ... in order, on rank 0. When stop() turns true, no further problem is started on rank 0 and
/// the other ranks are told to skip theirs; what they already finished is still delivered. Serial
/// (one rank): each problem in turn on this process.
/// distribute false: on this process only (a solver the other ranks do not have, e.g. MCNV's levels).
void solve_problems(const solver::Solver& solver, const std::vector<solver::EncounterProblem>& problems,
                    bool distribute, const std::function<bool()>& stop,
                    const std::function<void(std::size_t, solver::FrequencyResult&&)>& done);

/// The other ranks' side: solves what rank 0 sends until it says the run is over.
void serve_problems(const solver::Solver& solver);

/// Ends every rank of the job with this exit code (MPI_Abort) when there are several: an error on
/// one rank (bad input, no memory) would leave the others waiting. No-op without MPI.
void cluster_abort(int code);

/// Rank 0: tells the other ranks that the run is over (also when it ends in an error: the
/// destructor of ClusterSession calls it); idempotent.
void release_workers();

}  // namespace seabem::app
