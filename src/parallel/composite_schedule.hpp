// The rounds of a compositing strategy (composite.hpp), as every rank can compute them for
// every other rank. Internal to the compositor.
//
// A round says, per rank, which ranks it sends to and the region it keeps afterwards (empty:
// it drops out). In a round, rank s sends rank t the part of s's active rectangle inside
// t's kept region. Folding (binary swap's non-power-of-two ranks) is a round in which a rank
// sends its whole region to one partner and keeps nothing; a radix-k round is groups whose
// members all send to each other and keep one part each of the group's region.
#pragma once

#include <vector>

#include "parallel/composite.hpp"
#include "parallel/pixel_rect.hpp"

namespace strata::parallel::detail {

struct Round {
  std::vector<std::vector<int>> sends;  ///< per rank: the ranks it sends to (ascending)
  std::vector<std::vector<int>> recvs;  ///< per rank: the ranks it receives from (ascending)
  std::vector<PixelRect> keep;          ///< per rank: its region after the round
};

/// The strategy's rounds for `ranks` ranks and a width x height image.
std::vector<Round> schedule(int ranks, int width, int height, const CompositeOptions& options);

/// Every rank's active rectangle after each round: result[i][r] is rank r's before round i
/// (result[0] = `initial`), the last entry after all rounds; kept within each rank's region.
std::vector<std::vector<PixelRect>> active_after_rounds(const std::vector<Round>& rounds,
                                                        const std::vector<PixelRect>& initial);

/// The part t of k of a region, split into bands of rows.
PixelRect band(const PixelRect& region, int k, int t);

}  // namespace strata::parallel::detail
