// The arfds side of the MPI backend, compiled into arfds when CMake finds MPI
// (cmake/montecarlo.cmake). arfds does not link MPI: Open MPI's libraries
// slowed the start of every arfds process, `--version` included
// (docs/montecarlo.md, "MPI"). This
// registers a factory that loads the backend module (ARFDS_MPI_MODULE, built
// beside arfds) from the running executable's folder, the first time it is
// asked for one: under an MPI launcher only (apps/cmd_montecarlo.cpp).
#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "engine/host/montecarlo/distributed.hpp"

#ifndef ARFDS_MPI_MODULE
#error "cmake/montecarlo.cmake defines ARFDS_MPI_MODULE, the module's file name"
#endif

namespace {

using arfds::mc::Distributed;

std::unique_ptr<Distributed> fail(const std::string& what) {
  std::fprintf(stderr, "arfds: started by an MPI launcher, but %s\n", what.c_str());
  return nullptr;
}

// The folder of the running executable, with its trailing '/'; empty if unknown.
std::string exe_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf);
  if (n <= 0) return {};
  if (static_cast<std::size_t>(n) >= sizeof buf) {  // cut short
    errno = ENAMETOOLONG;
    return {};
  }
  const std::string p(buf, static_cast<std::size_t>(n));
  return p.substr(0, p.rfind('/') + 1);
}

std::unique_ptr<Distributed> load_and_make(int* argc, char*** argv) {
  const std::string dir = exe_dir();
  const int err = errno;
  if (dir.empty()) return fail(std::string("/proc/self/exe does not name this program: ") + std::strerror(err));
  const std::string path = dir + ARFDS_MPI_MODULE;
  // RTLD_LOCAL is enough: Open MPI loads its components (mca_*.so) with dlopen, and some
  // (mca_pml_ob1.so, mca_btl_tcp.so) are not linked against libmpi/libopen-pal but find
  // those symbols in the global scope; Open MPI 3 and later put its own libraries there
  // in MPI_Init, whoever loaded them (checked with Debian 12's 4.1.4: absent from the
  // global scope before MPI_Init, present after; 2 ranks under `mpirun --mca pml ob1
  // --mca btl tcp,self`). An older Open MPI would need RTLD_GLOBAL here.
  void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    // glibc's message starts "<path>: " when the file itself is the problem: not twice.
    std::string why = ::dlerror();
    if (why.compare(0, path.size() + 2, path + ": ") == 0) why.erase(0, path.size() + 2);
    return fail("its MPI backend " + path + " does not load: " + why);
  }
  // Never dlclose'd: the backend lives as long as the process (MPI is initialised once).
  const auto entry = reinterpret_cast<arfds::mc::MpiEntryPoint>(::dlsym(h, arfds::mc::kMpiEntryPoint));
  if (!entry) return fail("its MPI backend " + path + " has no entry point: " + ::dlerror());
  const auto make = entry(arfds::mc::kDistributedAbi);
  if (!make) return fail("its MPI backend " + path + " was built for another arfds (rebuild both)");
  return make(argc, argv);
}

const bool registered = [] {
  arfds::mc::distributed_factory() = &load_and_make;
  return true;
}();

}  // namespace
