#include "common/mpi_communicator.hpp"

#include <mpi.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "common/error.hpp"

namespace ogmp {
namespace {

constexpr int kTag = 7177;

std::string slice_bytes(const void* data, size_t bytes) {
  return std::string(static_cast<const char*>(data), bytes);
}

}  // namespace

bool MpiCommunicator::launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

MpiCommunicator::MpiCommunicator(double timeout_s) : timeout_(timeout_s) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  // Errors come back as codes (and end the job through abort()), not as MPI's own exit.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() {
  MPI_Finalize();
}

void MpiCommunicator::abort(const std::string& message) {
  std::fprintf(stderr, "ogmp: rank %d of %d: %s\n", rank_, size_, message.c_str());
  std::fflush(stderr);
  std::fflush(stdout);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::_Exit(1);  // MPI_Abort does not return; this only satisfies [[noreturn]]
}

std::vector<std::string> MpiCommunicator::exchange(std::vector<Send> sends,
                                                   const std::vector<int>& sources,
                                                   const char* what) {
  std::vector<MPI_Request> requests(sends.size());
  for (size_t k = 0; k < sends.size(); ++k) {
    if (sends[k].bytes.size() > static_cast<size_t>(INT_MAX)) {
      abort(std::string(what) + ": a message of " + std::to_string(sends[k].bytes.size()) +
            " bytes exceeds MPI's 2 GiB count limit");
    }
    MPI_Isend(sends[k].bytes.data(), static_cast<int>(sends[k].bytes.size()), MPI_BYTE,
              sends[k].peer, kTag, MPI_COMM_WORLD, &requests[k]);
    bytes_sent_ += static_cast<long long>(sends[k].bytes.size());
  }
  std::vector<std::string> received(sources.size());
  std::vector<bool> have(sources.size(), false);
  size_t pending = sources.size();
  bool sent = requests.empty();
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  for (long long polls = 0; pending > 0 || !sent; ++polls) {
    for (size_t k = 0; k < sources.size(); ++k) {
      if (have[k]) continue;
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(sources[k], kTag, MPI_COMM_WORLD, &flag, &status);
      if (!flag) continue;
      int count = 0;
      MPI_Get_count(&status, MPI_BYTE, &count);
      received[k].resize(static_cast<size_t>(count));
      MPI_Recv(received[k].data(), count, MPI_BYTE, sources[k], kTag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      have[k] = true;
      --pending;
    }
    if (!sent) {
      int flag = 0;
      MPI_Testall(static_cast<int>(requests.size()), requests.data(), &flag, MPI_STATUSES_IGNORE);
      sent = flag != 0;
    }
    if (pending == 0 && sent) break;
    if (std::chrono::steady_clock::now() > deadline) {
      std::string missing;
      for (size_t k = 0; k < sources.size(); ++k)
        if (!have[k]) missing += (missing.empty() ? "" : ", ") + std::to_string(sources[k]);
      // All received: a large send waits for its receiver to take it; name those receivers.
      if (missing.empty()) {
        for (size_t k = 0; k < requests.size(); ++k) {
          int done = 0;
          MPI_Test(&requests[k], &done, MPI_STATUS_IGNORE);
          if (!done) missing += (missing.empty() ? "" : ", ") + std::to_string(sends[k].peer);
        }
      }
      char seconds[32];
      std::snprintf(seconds, sizeof(seconds), "%g", timeout_.count());
      abort(std::string(what) + ": no answer within " + seconds +
            " s (train.rank_timeout_s) from rank " +
            (missing.empty() ? std::string("(a receiver of this rank's data)") : missing) +
            ", which died or hangs; ending the job");
    }
    // Spin briefly (a reply is usually close), then yield the core to the rank's own threads.
    if (polls > 2000)
      std::this_thread::sleep_for(std::chrono::microseconds(polls > 20000 ? 500 : 20));
  }
  return received;
}

template <typename Scalar>
void MpiCommunicator::ordered_sum_impl(
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& blocks,
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& out) {
  const Eigen::Index len = blocks.rows();
  const auto begin = [&](int q) { return len * q / size_; };
  const auto count = [&](int q) { return begin(q + 1) - begin(q); };
  // 1. Rank q sums slice q of every block: each rank sends it the slice of its own blocks.
  std::vector<Send> sends;
  std::vector<int> peers;
  for (int q = 0; q < size_; ++q) {
    if (q == rank_) continue;
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> part =
        blocks.middleRows(begin(q), count(q));
    sends.push_back({q, slice_bytes(part.data(), sizeof(Scalar) * part.size())});
    peers.push_back(q);
  }
  std::vector<std::string> parts = exchange(std::move(sends), peers, "reduction");
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> mine =
      Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Zero(count(rank_));
  size_t next = 0;
  for (int q = 0; q < size_; ++q) {
    if (q == rank_) {
      for (Eigen::Index c = 0; c < blocks.cols(); ++c)
        mine += blocks.col(c).segment(begin(rank_), count(rank_));
      continue;
    }
    const std::string& p = parts[next++];
    const auto n = static_cast<Eigen::Index>(p.size() / sizeof(Scalar));
    if (count(rank_) == 0) continue;
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> theirs(count(rank_), n / count(rank_));
    std::memcpy(theirs.data(), p.data(), p.size());
    for (Eigen::Index c = 0; c < theirs.cols(); ++c) mine += theirs.col(c);
  }
  // 2. Every rank collects the summed slices.
  std::vector<std::string> slices =
      all_gather(slice_bytes(mine.data(), sizeof(Scalar) * static_cast<size_t>(mine.size())));
  out.resize(len);
  for (int q = 0; q < size_; ++q) {
    if (static_cast<Eigen::Index>(slices[static_cast<size_t>(q)].size()) !=
        count(q) * static_cast<Eigen::Index>(sizeof(Scalar))) {
      abort("reduction: rank " + std::to_string(q) + " holds a vector of another length");
    }
    std::memcpy(out.data() + begin(q), slices[static_cast<size_t>(q)].data(),
                slices[static_cast<size_t>(q)].size());
  }
}

void MpiCommunicator::ordered_sum(const Eigen::MatrixXf& blocks, Eigen::VectorXf& out) {
  ordered_sum_impl(blocks, out);
}
void MpiCommunicator::ordered_sum(const Eigen::MatrixXd& blocks, Eigen::VectorXd& out) {
  ordered_sum_impl(blocks, out);
}

std::vector<std::string> MpiCommunicator::all_gather(const std::string& mine) {
  std::vector<Send> sends;
  std::vector<int> peers;
  for (int q = 0; q < size_; ++q) {
    if (q == rank_) continue;
    sends.push_back({q, mine});
    peers.push_back(q);
  }
  std::vector<std::string> theirs = exchange(std::move(sends), peers, "gathering");
  std::vector<std::string> all;
  size_t next = 0;
  for (int q = 0; q < size_; ++q) all.push_back(q == rank_ ? mine : std::move(theirs[next++]));
  return all;
}

std::vector<std::string> MpiCommunicator::gather(const std::string& mine) {
  if (rank_ != 0) {
    exchange({{0, mine}}, {}, "gathering on rank 0");
    return {};
  }
  std::vector<int> peers;
  for (int q = 1; q < size_; ++q) peers.push_back(q);
  std::vector<std::string> all = exchange({}, peers, "gathering on rank 0");
  all.insert(all.begin(), mine);
  return all;
}

void MpiCommunicator::broadcast(std::string& bytes) {
  if (rank_ == 0) {
    std::vector<Send> sends;
    for (int q = 1; q < size_; ++q) sends.push_back({q, bytes});
    exchange(std::move(sends), {}, "broadcast from rank 0");
  } else {
    bytes = std::move(exchange({}, {0}, "broadcast from rank 0")[0]);
  }
}

}  // namespace ogmp
