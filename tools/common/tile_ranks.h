#pragma once
// The processes that share a survey's tiles (olsa_tiles): one, or the ranks of an MPI job
// (olsa_tiles_mpi, built when CMake finds MPI). Each takes a block of consecutive tiles (row by
// row, firstTile); the combining calls below are collective: every process calls them in the
// same order.
// tile_ranks_local.cpp implements one process, tile_ranks_mpi.cpp MPI.
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::tools {

class TileRanks {
 public:
  /// Starts MPI (MPI_Init) when built with it.
  TileRanks(int& argc, char**& argv);
  /// Ends it (MPI_Finalize).
  ~TileRanks();
  TileRanks(const TileRanks&) = delete;
  TileRanks& operator=(const TileRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// "MPI, 4 ranks" or "one process", for messages.
  std::string describe() const;

  /// Waits until every process has called it.
  void barrier() const;
  /// Whether every process's `ok` is true; if not, `message` becomes (on every process) the
  /// message of the lowest rank that failed.
  bool allSucceeded(bool ok, std::string& message) const;
  /// Element-wise over the processes: the least value, the sum.
  void minimum(std::vector<double>& values) const;
  void sum(std::vector<double>& values) const;
  /// Every process's values in rank order on rank 0 (empty elsewhere).
  std::vector<double> gatherToFirst(const std::vector<double>& mine) const;
  /// Sends outgoing[r] to rank r (outgoing has size() entries); returns what every rank sent to
  /// this one, concatenated in rank order.
  std::vector<double> exchange(const std::vector<std::vector<double>>& outgoing) const;

  /// The first tile of `rank` among `tiles`: rank r anneals [firstTile(r), firstTile(r + 1)).
  std::int32_t firstTile(int rank, std::int32_t tiles) const {
    return static_cast<std::int32_t>(static_cast<std::int64_t>(rank) * tiles / size_);
  }
  /// The rank that anneals tile t.
  int ownerOf(std::int32_t t, std::int32_t tiles) const {
    int r = static_cast<int>(static_cast<std::int64_t>(t) * size_ / tiles);  // a guess, then exact
    while (r > 0 && t < firstTile(r, tiles)) --r;
    while (r + 1 < size_ && t >= firstTile(r + 1, tiles)) ++r;
    return r;
  }

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace olsa::tools
