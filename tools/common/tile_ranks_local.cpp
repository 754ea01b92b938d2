#include "tile_ranks.h"

namespace olsa::tools {

TileRanks::TileRanks(int&, char**&) {}
TileRanks::~TileRanks() = default;
std::string TileRanks::describe() const { return "one process"; }
void TileRanks::barrier() const {}
bool TileRanks::allSucceeded(bool ok, std::string&) const { return ok; }
void TileRanks::minimum(std::vector<double>&) const {}
void TileRanks::sum(std::vector<double>&) const {}
std::vector<double> TileRanks::gatherToFirst(const std::vector<double>& mine) const { return mine; }
std::vector<double> TileRanks::exchange(const std::vector<std::vector<double>>& outgoing) const { return outgoing.at(0); }

}  // namespace olsa::tools
