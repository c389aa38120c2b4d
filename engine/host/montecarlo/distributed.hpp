// How a study is spread over processes (MPI ranks). The engine knows only
// this interface; the MPI implementation lives in apps/mpi/montecarlo_mpi.cpp,
// is compiled only when CMake finds MPI (cmake/montecarlo.cmake), and
// registers itself here from a static initialiser.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace arfds::mc {

class Distributed {
 public:
  virtual ~Distributed() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every rank's text, at rank 0 (in rank order); other ranks get an empty list.
  virtual std::vector<std::string> gather(const std::string& mine) = 0;
  // Rank 0's value, at every rank.
  virtual std::string broadcast(const std::string& from_root) = 0;
  // The largest of the ranks' values, at every rank.
  virtual int max(int v) = 0;
  virtual void barrier() = 0;
};

using DistributedFactory = std::unique_ptr<Distributed> (*)(int* argc, char*** argv);

// Set by the MPI backend when it is linked in (nullptr otherwise).
DistributedFactory& distributed_factory();
// True when this process was started by mpirun/srun (the launcher's environment).
bool launched_by_mpi();

}  // namespace arfds::mc
