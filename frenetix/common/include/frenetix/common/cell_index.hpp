#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace frenetix {

/// Items registered to the cells of a uniform grid, stored CSR (the item ids of all cells in one
/// array, cell c's at starts[c]..starts[c + 1]): built once by a counting sort, read per cell.
/// The grid's geometry (origin, cell size, which cells an item covers) stays with its user: the
/// reference frame and the road index each decide it their own way.
class CellIndex {
  public:
    /// `for_cells(item, f)` calls f(cell) for every cell (0..cells-1) item covers; items are
    /// listed per cell in ascending order.
    template <class ForCells>
    void build(std::size_t cells, std::size_t items, ForCells&& for_cells) {
        std::vector<std::uint32_t> count(cells + 1, 0);
        for (std::size_t k = 0; k < items; ++k)
            for_cells(k, [&](std::size_t c) { ++count[c + 1]; });
        for (std::size_t c = 1; c < count.size(); ++c)
            count[c] += count[c - 1];
        starts_ = count;
        items_.resize(count.back());
        std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
        for (std::size_t k = 0; k < items; ++k) {
            for_cells(k, [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(k); });
        }
    }

    /// The items registered to cell c (empty before build).
    [[nodiscard]] std::span<const std::uint32_t> items(std::size_t c) const {
        if (c + 1 >= starts_.size())
            return {};
        return {items_.data() + starts_[c], starts_[c + 1] - starts_[c]};
    }

  private:
    std::vector<std::uint32_t> starts_, items_;
};

}  // namespace frenetix
