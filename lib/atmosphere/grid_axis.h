// One axis of a tabulated function: increasing nodes, optionally periodic over 2π, and the
// cell that holds a coordinate with the fraction of the way across it: by arithmetic on
// evenly spaced nodes, and in O(1) through bins on near-uniform grids otherwise.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace plenoscene {

class GridAxis {
 public:
  struct Cell {
    std::uint32_t lower, upper;  // node indices; upper = lower + 1, 0 across the periodic wrap, lower for a single node
    double t;                    // 0 at the lower node, 1 at the upper
  };

  // Nodes increasing; periodic ones within [0, 2π), the last node's cell wrapping to the
  // first node + 2π. A non-periodic axis clamps coordinates to its first and last nodes.
  GridAxis(const std::vector<double>& nodes, bool periodic);

  // x in [−π, 2π) on a periodic axis (an atan2 or an azimuth in [0, 2π)).
  Cell cell(double x) const {
    if (periodic_) {  // → [start, start + 2π), without branches
      x += x < 0 ? kTwoPi : 0.0;
      x += x < start_ ? kTwoPi : 0.0;
    }
    x = !(x > start_) ? start_ : (x > end_ ? end_ : x);  // NaN → start
    if (uniform_) {                                      // the cell by arithmetic alone
      const double u = (x - start_) * binScale_;
      const std::uint32_t i = std::min(lastCell_, static_cast<std::uint32_t>(u));
      return {i, cells_[i].upper, u - i};
    }
    const std::size_t bin = static_cast<std::size_t>((x - start_) * binScale_);
    const Bin& b = bins_[bin < bins_.size() ? bin : bins_.size() - 1];
    std::uint32_t i = b.cell + (x >= b.nextEnd);      // the one step of near-uniform grids, without a branch
    while (i < lastCell_ && cells_[i].end <= x) ++i;  // more on uneven grids
    const CellNodes& c = cells_[i];
    return {i, c.upper, (x - c.start) * c.inverseWidth};
  }

 private:
  static constexpr double kTwoPi = 6.283185307179586476925;
  struct CellNodes {  // what a lookup reads of one cell, together
    double start, end;
    double inverseWidth;  // 1 / (end − start); 0 for a single node
    std::uint32_t upper;  // node index at the end
  };
  bool periodic_;
  bool uniform_ = false;  // cells of equal width (to 1e-12 relative): binScale_ is cells per unit of x
  std::vector<CellNodes> cells_;
  std::uint32_t lastCell_ = 0;
  struct Bin {           // of a uniform partition of [start, end] into 4 bins per node
    std::uint32_t cell;  // the last cell starting at or before the bin's start
    double nextEnd;      // where that cell ends, if it is not the last cell; +∞ otherwise
  };
  std::vector<Bin> bins_;
  double start_ = 0, end_ = 0, binScale_ = 0;  // binScale_: bins per unit of x
};

}  // namespace plenoscene
