#include "atmosphere/grid_axis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plenoscene {

GridAxis::GridAxis(const std::vector<double>& nodes, bool periodic) : periodic_(periodic) {
  std::vector<double> v = nodes;
  if (periodic) v.push_back(nodes.front() + kTwoPi);  // the wrap cell
  if (v.size() == 1) v.push_back(nodes.front());      // one node: one cell of zero width
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const double width = v[i + 1] - v[i];
    const std::size_t upper = i + 1 < nodes.size() ? i + 1 : (periodic ? 0 : nodes.size() - 1);
    cells_.push_back({v[i], v[i + 1], width > 0 ? 1 / width : 0.0, static_cast<std::uint32_t>(upper)});
  }
  lastCell_ = static_cast<std::uint32_t>(cells_.size() - 1);
  start_ = v.front();
  end_ = v.back();
  const double width = (end_ - start_) / cells_.size();
  uniform_ = end_ > start_ && std::all_of(cells_.begin(), cells_.end(), [&](const CellNodes& c) {
               return std::abs(c.end - c.start - width) <= 1e-12 * width;
             });
  if (uniform_) {
    binScale_ = 1 / width;
    return;
  }
  const std::size_t binCount = 4 * v.size();
  binScale_ = end_ > start_ ? binCount / (end_ - start_) : 0.0;
  std::uint32_t i = 0;
  for (std::size_t b = 0; b < binCount; ++b) {
    const double binStart = start_ + (end_ - start_) * b / binCount;
    while (i < lastCell_ && cells_[i].end <= binStart) ++i;
    bins_.push_back({i, i < lastCell_ ? cells_[i].end : std::numeric_limits<double>::infinity()});
  }
}

}  // namespace plenoscene
