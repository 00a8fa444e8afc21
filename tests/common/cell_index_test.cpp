// CellIndex: the CSR built by counting sort lists each cell's items in ascending order.
#include <vector>

#include <gtest/gtest.h>

#include <frenetix/common/cell_index.hpp>

namespace frenetix {
namespace {

TEST(CellIndex, ListsEachCellsItemsInAscendingOrder) {
    // Item k covers cells first[k]..last[k] of 4.
    const std::vector<std::size_t> first{2, 0, 1, 3}, last{3, 1, 2, 3};
    CellIndex index;
    EXPECT_TRUE(index.items(0).empty());  // before build
    index.build(4, first.size(), [&](std::size_t k, auto&& f) {
        for (std::size_t c = first[k]; c <= last[k]; ++c)
            f(c);
    });
    const auto as_vector = [&](std::size_t c) {
        const auto s = index.items(c);
        return std::vector<std::uint32_t>(s.begin(), s.end());
    };
    EXPECT_EQ(as_vector(0), (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(as_vector(1), (std::vector<std::uint32_t>{1, 2}));
    EXPECT_EQ(as_vector(2), (std::vector<std::uint32_t>{0, 2}));
    EXPECT_EQ(as_vector(3), (std::vector<std::uint32_t>{0, 3}));
    EXPECT_TRUE(index.items(4).empty());  // past the grid
}

}  // namespace
}  // namespace frenetix
