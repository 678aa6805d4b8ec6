#pragma once
// The ranks of one data-parallel run (`mpirun -np R ogmp train`), seen through the few
// collectives the learner needs. Every reduction runs in a fixed order (rank order, then each
// rank's blocks in order), never in MPI's own summation order, so that R ranks holding N envs
// each compute bit for bit what one rank holding R * N envs computes. The single-process
// implementation below is what a run without MPI uses; common/mpi_communicator.hpp is the MPI
// one, and make_world_communicator() picks between them.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace ogmp {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool is_root() const { return rank() == 0; }

  // out = 0 + b_0 + b_1 + ... over every rank's blocks in (rank, column) order, element by
  // element, on every rank. `blocks` holds this rank's blocks as columns (len x local blocks);
  // every rank passes the same len.
  virtual void ordered_sum(const Eigen::MatrixXf& blocks, Eigen::VectorXf& out) = 0;
  virtual void ordered_sum(const Eigen::MatrixXd& blocks, Eigen::VectorXd& out) = 0;
  // Every rank's bytes, in rank order, on every rank (lengths may differ).
  virtual std::vector<std::string> all_gather(const std::string& mine) = 0;
  // Every rank's bytes, in rank order, on rank 0; an empty list elsewhere.
  virtual std::vector<std::string> gather(const std::string& mine) = 0;
  // Rank 0's bytes on every rank.
  virtual void broadcast(std::string& bytes) = 0;
  // Bytes this rank has sent since it started (the benchmark's traffic figure).
  virtual long long bytes_sent() const = 0;
  // Ends the whole job at once, from any rank, after `message` is printed (a rank that cannot
  // go on must not leave the others waiting).
  [[noreturn]] virtual void abort(const std::string& message) = 0;
};

// The whole run in one process.
class SingleProcess final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void ordered_sum(const Eigen::MatrixXf& blocks, Eigen::VectorXf& out) override {
    sum_columns(blocks, out);
  }
  void ordered_sum(const Eigen::MatrixXd& blocks, Eigen::VectorXd& out) override {
    sum_columns(blocks, out);
  }
  std::vector<std::string> all_gather(const std::string& mine) override { return {mine}; }
  std::vector<std::string> gather(const std::string& mine) override { return {mine}; }
  void broadcast(std::string&) override {}
  long long bytes_sent() const override { return 0; }
  [[noreturn]] void abort(const std::string& message) override;

  // out = 0 + column 0 + column 1 + ...: the order every implementation reproduces.
  template <typename Matrix, typename Vector>
  static void sum_columns(const Matrix& blocks, Vector& out) {
    out.setZero(blocks.rows());
    for (Eigen::Index c = 0; c < blocks.cols(); ++c) out += blocks.col(c);
  }
};

// The communicator of this process: MPI's world when ogmp was started by an MPI launcher
// (mpirun, srun) and built with MPI, the single process otherwise. A launch of several ranks
// of an ogmp built without MPI is refused (each copy would train alone). `timeout_s` bounds
// every wait for another rank: a rank that died or hangs ends the job with its number named.
std::unique_ptr<Communicator> make_world_communicator(double timeout_s);

}  // namespace ogmp
