// make_world_communicator(): the one place that knows whether this ogmp was built with MPI.
#include <cstdio>
#include <cstdlib>

#include "common/communicator.hpp"
#include "common/error.hpp"
#ifdef OGMP_HAVE_MPI
#include "common/mpi_communicator.hpp"
#endif

namespace ogmp {

void SingleProcess::abort(const std::string& message) {
  std::fprintf(stderr, "ogmp: error: %s\n", message.c_str());
  std::fflush(stderr);
  std::exit(1);
}

std::unique_ptr<Communicator> make_world_communicator(double timeout_s) {
#ifdef OGMP_HAVE_MPI
  if (MpiCommunicator::launched_by_mpi()) return std::make_unique<MpiCommunicator>(timeout_s);
#else
  (void)timeout_s;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* size = std::getenv(v);
    if (size != nullptr && std::atoi(size) > 1) {
      throw Error(std::string("started as one of ") + size +
                  " MPI ranks, but this ogmp was built without MPI (each copy would train "
                  "alone): install libopenmpi-dev and rebuild (CMake finds it; OGMP_WITH_MPI)");
    }
  }
#endif
  return std::make_unique<SingleProcess>();
}

}  // namespace ogmp
