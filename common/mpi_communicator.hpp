#pragma once
// The Communicator over MPI (Open MPI from Debian: libopenmpi-dev). Built only where CMake
// finds MPI (OGMP_WITH_MPI); the rest of ogmp sees common/communicator.hpp alone.
//
// Every collective is point-to-point messages that this rank polls for (MPI_Iprobe / MPI_Test)
// against a deadline, so that a rank that died or hangs is noticed and named: the job then ends
// through MPI_Abort instead of waiting for ever. Reductions are done by hand in rank order
// (communicator.hpp), so their results do not depend on MPI's algorithms.
#include <chrono>

#include "common/communicator.hpp"

namespace ogmp {

class MpiCommunicator final : public Communicator {
 public:
  // Initialises MPI (threads: only the calling thread talks to MPI); finalises it on
  // destruction.
  explicit MpiCommunicator(double timeout_s);
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void ordered_sum(const Eigen::MatrixXf& blocks, Eigen::VectorXf& out) override;
  void ordered_sum(const Eigen::MatrixXd& blocks, Eigen::VectorXd& out) override;
  std::vector<std::string> all_gather(const std::string& mine) override;
  std::vector<std::string> gather(const std::string& mine) override;
  void broadcast(std::string& bytes) override;
  long long bytes_sent() const override { return bytes_sent_; }
  [[noreturn]] void abort(const std::string& message) override;

  // Whether this process was started by an MPI launcher (its environment says so).
  static bool launched_by_mpi();

 private:
  struct Send {
    int peer;
    std::string bytes;
  };
  // Sends each message, receives one message from each of `sources`, and returns those in
  // the order of `sources`; aborts naming the ranks not heard from when the deadline passes.
  std::vector<std::string> exchange(std::vector<Send> sends, const std::vector<int>& sources,
                                    const char* what);
  template <typename Scalar>
  void ordered_sum_impl(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& blocks,
                        Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& out);

  int rank_ = 0, size_ = 1;
  std::chrono::duration<double> timeout_;
  long long bytes_sent_ = 0;
};

}  // namespace ogmp
