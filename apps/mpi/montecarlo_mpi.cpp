// The MPI backend of `arfds montecarlo`: the module arfds_mpi.so, built beside
// arfds only when CMake finds MPI (cmake/montecarlo.cmake). arfds loads it only
// under an MPI launcher (apps/mpi/load_mpi_backend.cpp), so other runs do not
// pay for MPI's libraries at start-up. It uses nothing of the engine but the
// header-only Distributed class, and exports only its entry point (the module
// is built with hidden visibility).
// Only the C API: the deprecated C++ bindings warn under -Wextra.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/host/montecarlo/distributed.hpp"

namespace {

class MpiDistributed final : public arfds::mc::Distributed {
 public:
  MpiDistributed(int* argc, char*** argv) {
    int inited = 0;
    MPI_Initialized(&inited);
    if (!inited) MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiDistributed() override {
    int fin = 0;
    MPI_Finalized(&fin);
    if (!fin) MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<std::string> gather(const std::string& mine) override {
    int n = static_cast<int>(mine.size());
    std::vector<int> sizes(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
    MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<char> buf;
    if (rank_ == 0) {
      int total = 0;
      for (int r = 0; r < size_; ++r) {
        offsets[static_cast<std::size_t>(r)] = total;
        total += sizes[static_cast<std::size_t>(r)];
      }
      buf.resize(static_cast<std::size_t>(total) + 1);
    }
    MPI_Gatherv(mine.data(), n, MPI_CHAR, buf.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
    std::vector<std::string> out;
    if (rank_ == 0)
      for (int r = 0; r < size_; ++r)
        out.emplace_back(buf.data() + offsets[static_cast<std::size_t>(r)],
                         static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)]));
    return out;
  }

  std::string broadcast(const std::string& from_root) override {
    int n = static_cast<int>(from_root.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string s = rank_ == 0 ? from_root : std::string(static_cast<std::size_t>(n), '\0');
    MPI_Bcast(s.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
    return s;
  }

  int max(int v) override {
    int m = 0;
    MPI_Allreduce(&v, &m, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return m;
  }
  void barrier() override { MPI_Barrier(MPI_COMM_WORLD); }

 private:
  int rank_ = 0, size_ = 1;
};

std::unique_ptr<arfds::mc::Distributed> make(int* argc, char*** argv) {
  return std::make_unique<MpiDistributed>(argc, argv);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) arfds::mc::DistributedFactory arfds_mpi_factory(int abi) {
  return abi == arfds::mc::kDistributedAbi ? &make : nullptr;
}
