// SPDX-License-Identifier: GPL-3.0-or-later
// MPI distribution of the frequency problems (apps/cluster.hpp, docs/cluster.md). Messages: rank 0
// sends each problem as JSON (tag kProblem), a rank answers every problem with its result's JSON
// (tag kResult; empty text: skipped after kSkip); kDone ends a rank's service. With SOLV
// DISTRIBUTED every rank solves every problem together: rank 0 sends it to all (tag kJoin, no
// answer) and joins the solve itself.
#include "cluster.hpp"

#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <limits>
#include <thread>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "seabem/error.hpp"
#include "seabem/io/frequency_cache.hpp"
#include "seabem/solver/distributed.hpp"

extern "C" void openblas_set_num_threads(int threads);

namespace seabem::app {
namespace {

constexpr int kProblem = 1, kResult = 2, kSkip = 3, kDone = 4, kJoin = 5;
bool initialised = false;
bool released = false;
int rank_ = 0, size_ = 1;

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE"); }

void send_text(const std::string& text, int to, int tag) {
  SEABEM_REQUIRE(text.size() < static_cast<std::size_t>(std::numeric_limits<int>::max()),
                 "cluster: a message of 2 GiB or more (use fewer panels values per result)");
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(int from, int tag, MPI_Status* status = nullptr) {
  MPI_Status st;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &st);
  int count = 0;
  MPI_Get_count(&st, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (status) *status = st;
  return text;
}

std::string problem_json(const solver::EncounterProblem& p) {
  nlohmann::json j;
  j["omega_e"] = p.omega_e;
  j["speed"] = p.speed;
  j["waves"] = nlohmann::json::array();
  for (const auto& w : p.waves) j["waves"].push_back({w.omega, w.beta});
  return j.dump();
}

solver::EncounterProblem problem_from_json(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  solver::EncounterProblem p;
  p.omega_e = j.at("omega_e").get<double>();
  p.speed = j.at("speed").get<double>();
  for (const auto& w : j.at("waves")) p.waves.push_back({w[0].get<double>(), w[1].get<double>()});
  return p;
}

}  // namespace

ClusterSession::ClusterSession(int& argc, char**& argv) {
  if (!launched_by_mpirun()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  // The cores of a machine shared by its ranks (unless OMP_NUM_THREADS or --threads says
  // otherwise), and OpenBLAS's own threads (pthreads in Debian) matched to them: two ranks' BLAS
  // threads spinning on the same cores would halve the throughput.
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  int threads = omp_get_max_threads();
  if (!std::getenv("OMP_NUM_THREADS") && local)
    threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, std::atoi(local)));
  omp_set_num_threads(threads);
  if (!std::getenv("OPENBLAS_NUM_THREADS")) openblas_set_num_threads(threads);
}

void cluster_abort(int code) {
  if (initialised && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

ClusterSession::~ClusterSession() {
  if (!initialised) return;
  release_workers();
  solver::finalise_distributed();  // PETSc ends before MPI
  MPI_Finalize();
}

int cluster_rank() { return rank_; }
int cluster_size() { return size_; }

void release_workers() {
  if (!initialised || rank_ != 0 || released) return;
  released = true;
  for (int r = 1; r < size_; ++r) MPI_Send(nullptr, 0, MPI_CHAR, r, kDone, MPI_COMM_WORLD);
}

void solve_problems(const solver::Solver& solver, const std::vector<solver::EncounterProblem>& problems,
                    bool distribute, const std::function<bool()>& stop,
                    const std::function<void(std::size_t, solver::FrequencyResult&&)>& done) {
  const int ranks = initialised && distribute ? size_ : 1;
  if (ranks > 1 && solver.settings().operator_kind == solver::OperatorKind::Distributed) {
    for (std::size_t k = 0; k < problems.size() && !stop(); ++k) {
      for (int r = 1; r < ranks; ++r) send_text(problem_json(problems[k]), r, kJoin);
      done(k, solver.solve(problems[k]));
    }
    return;
  }
  for (std::size_t k = 0; k < problems.size(); ++k)
    if (k % ranks != 0) send_text(problem_json(problems[k]), static_cast<int>(k % ranks), kProblem);
  bool stopped = false;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const int owner = static_cast<int>(k % ranks);
    if (!stopped && stop()) {
      stopped = true;
      for (int r = 1; r < ranks; ++r) MPI_Send(nullptr, 0, MPI_CHAR, r, kSkip, MPI_COMM_WORLD);
    }
    if (owner == 0) {
      if (stopped) continue;
      done(k, solver.solve(problems[k]));
      continue;
    }
    const std::string text = receive_text(owner, kResult);
    if (!text.empty()) done(k, io::result_from_message(text, problems[k]));
  }
}

void serve_problems(const solver::Solver& solver) {
  bool skipping = false;
  for (;;) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    const std::string text = receive_text(0, st.MPI_TAG);
    if (st.MPI_TAG == kDone) return;
    if (st.MPI_TAG == kJoin) {  // one problem solved by every rank together; rank 0 keeps the result
      try {
        (void)solver.solve(problem_from_json(text));
      } catch (const solver::Cancelled&) {
        // rank 0 was interrupted: it abandons the problem too
      }
      continue;
    }
    if (st.MPI_TAG == kSkip) {
      skipping = true;
      continue;
    }
    int flag = 0;  // a skip sent while this rank was busy overtakes the problems queued before it
    MPI_Iprobe(0, kSkip, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    if (flag) {
      receive_text(0, kSkip);
      skipping = true;
    }
    if (skipping) {
      send_text("", 0, kResult);
      continue;
    }
    send_text(io::result_message(solver.solve(problem_from_json(text))), 0, kResult);
  }
}

}  // namespace seabem::app
