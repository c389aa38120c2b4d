#include "engine/host/montecarlo/distributed.hpp"

#include <cstdlib>

namespace arfds::mc {

DistributedFactory& distributed_factory() {
  static DistributedFactory f = nullptr;
  return f;
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace arfds::mc
