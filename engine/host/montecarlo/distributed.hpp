// How a study is spread over processes (MPI ranks). The engine knows only
// this interface. The MPI implementation (apps/mpi/montecarlo_mpi.cpp) is a
// module, arfds_mpi.so, built beside arfds when CMake finds MPI
// (cmake/montecarlo.cmake); apps/mpi/load_mpi_backend.cpp registers a factory
// here that loads it on first use, so arfds itself does not link MPI.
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

// Set when the arfds program is built with the MPI backend (nullptr otherwise).
// The factory returns nullptr, having said why on stderr, if the backend cannot
// be loaded.
DistributedFactory& distributed_factory();
// The module's one entry point, `extern "C"` so that dlsym finds it by this name:
// given the interface version the program was built with, the module's factory,
// or nullptr if the module was built against another version of this header.
// Bump the version when the Distributed class changes.
constexpr int kDistributedAbi = 1;
constexpr const char* kMpiEntryPoint = "arfds_mpi_factory";
using MpiEntryPoint = DistributedFactory (*)(int abi);
// True when this process was started by mpirun/srun (the launcher's environment).
bool launched_by_mpi();

}  // namespace arfds::mc
