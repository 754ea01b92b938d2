#include "tile_ranks.h"

#include <mpi.h>

#include <climits>
#include <stdexcept>

namespace olsa::tools {

namespace {

int count(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error("olsa: more than INT_MAX values for one MPI message");
  return static_cast<int>(n);
}

/// Counts and displacements of a gather of `mine` values from every rank.
void layout(int size, int mine, std::vector<int>& counts, std::vector<int>& offsets, std::size_t& total) {
  counts.assign(static_cast<std::size_t>(size), 0);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  offsets.assign(static_cast<std::size_t>(size), 0);
  total = 0;
  for (int r = 0; r < size; ++r) {
    offsets[r] = count(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  count(total);
}

}  // namespace

TileRanks::TileRanks(int& argc, char**& argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

TileRanks::~TileRanks() { MPI_Finalize(); }

std::string TileRanks::describe() const { return "MPI, " + std::to_string(size_) + (size_ == 1 ? " rank" : " ranks"); }

void TileRanks::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

bool TileRanks::allSucceeded(bool ok, std::string& message) const {
  // The lowest failing rank, or size_ when none failed.
  int mine = ok ? size_ : rank_, first = size_;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size_) return true;
  int length = rank_ == first ? count(message.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
  return false;
}

void TileRanks::minimum(std::vector<double>& values) const {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), count(values.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
}

void TileRanks::sum(std::vector<double>& values) const {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), count(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

std::vector<double> TileRanks::gatherToFirst(const std::vector<double>& mine) const {
  std::vector<int> counts, offsets;
  std::size_t total = 0;
  layout(size_, count(mine.size()), counts, offsets, total);
  std::vector<double> all(rank_ == 0 ? total : 0);
  MPI_Gatherv(mine.data(), count(mine.size()), MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
  return all;
}

std::vector<double> TileRanks::exchange(const std::vector<std::vector<double>>& outgoing) const {
  std::vector<int> send_counts(static_cast<std::size_t>(size_)), send_offsets(static_cast<std::size_t>(size_));
  std::vector<double> send;
  for (int r = 0; r < size_; ++r) {
    send_offsets[r] = count(send.size());
    send_counts[r] = count(outgoing.at(static_cast<std::size_t>(r)).size());
    send.insert(send.end(), outgoing[r].begin(), outgoing[r].end());
  }
  std::vector<int> receive_counts(static_cast<std::size_t>(size_)), receive_offsets(static_cast<std::size_t>(size_));
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    receive_offsets[r] = count(total);
    total += static_cast<std::size_t>(receive_counts[r]);
  }
  std::vector<double> received(total);
  MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_DOUBLE, received.data(), receive_counts.data(),
                receive_offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  return received;
}

}  // namespace olsa::tools
