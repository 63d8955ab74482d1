#include "legged/checks.hpp"

#include <catch2/catch.hpp>

#include <vector>

#include "truth_table.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace legged_checks_test {
using legged::balanced;
using legged::cell;
using legged::leg_in_reach;

TEST_CASE("L_leg equals the reference table on 10x10", "[examples][legged]") {
    const auto rows = read_truth_table("leg_10x10.txt");
    REQUIRE(rows.size() == 10000);
    const legged::geometry geo;
    std::size_t i = 0;
    for (int x0 = 0; x0 < 10; ++x0)
        for (int y0 = 0; y0 < 10; ++y0)
            for (int x1 = 0; x1 < 10; ++x1)
                for (int y1 = 0; y1 < 10; ++y1, ++i) {
                    const auto& r = rows[i];
                    INFO("line " << i + 1);
                    REQUIRE(r.cells == std::array{x0, y0, x1, y1}); // lexicographic order
                    REQUIRE(leg_in_reach(geo, {x0, y0}, {x1, y1}) == (r.value == 1));
                }
}

TEST_CASE("L_leg: the default reach is dx^2 + dy^2 <= 6", "[examples][legged]") {
    const legged::geometry geo;
    CHECK(leg_in_reach(geo, {0, 0}, {0, 0}));
    CHECK(leg_in_reach(geo, {1, 1}, {0, 0}));
    CHECK(leg_in_reach(geo, {2, 1}, {0, 0}));
    CHECK_FALSE(leg_in_reach(geo, {2, 2}, {0, 0}));
    CHECK_FALSE(leg_in_reach(geo, {3, 0}, {0, 0}));
    CHECK(leg_in_reach(legged::geometry{1.5, 3.5}, {3, 0}, {0, 0}));
    // The boundary counts: 0 + 0 + 3^2 <= 3^2.
    CHECK(leg_in_reach(legged::geometry{3.0, 3.0}, {4, 4}, {4, 4}));
    CHECK_FALSE(leg_in_reach(legged::geometry{3.0, 3.0}, {4, 5}, {4, 4}));
}

TEST_CASE("L_bal: four legs", "[examples][legged]") {
    const std::vector<cell> legs{{1, 1}, {3, 1}, {1, 3}, {3, 3}};
    CHECK(balanced(legs, {2, 2}));
    CHECK_FALSE(balanced(legs, {2, 1})); // boundary
    CHECK_FALSE(balanced(legs, {1, 1})); // a vertex
    CHECK_FALSE(balanced(legs, {0, 2})); // outside
    // A quadrilateral whose fourth leg lies inside the triangle of the other three.
    const std::vector<cell> dart{{0, 0}, {4, 0}, {0, 4}, {1, 1}};
    CHECK(balanced(dart, {1, 2}));
    CHECK_FALSE(balanced(dart, {2, 2}));
}

TEST_CASE("L_bal: three legs (one lifted)", "[examples][legged]") {
    const std::vector<cell> legs{{1, 1}, {4, 1}, {1, 4}};
    CHECK(balanced(legs, {2, 2}));
    CHECK_FALSE(balanced(legs, {3, 2})); // on the hypotenuse x + y = 5
    CHECK_FALSE(balanced(legs, {3, 3}));
    CHECK_FALSE(balanced(legs, {1, 2})); // on a leg-to-leg edge
}

TEST_CASE("L_bal: collinear legs and too few legs never balance", "[examples][legged]") {
    CHECK_FALSE(balanced(std::vector<cell>{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {1, 1}));
    CHECK_FALSE(balanced(std::vector<cell>{{0, 0}, {2, 0}, {4, 0}}, {2, 0}));
    CHECK_FALSE(balanced(std::vector<cell>{{0, 0}, {2, 0}, {4, 0}}, {2, 1}));
    CHECK_FALSE(balanced(std::vector<cell>{{0, 0}, {4, 4}}, {2, 2}));
    CHECK_FALSE(balanced(std::vector<cell>{}, {2, 2}));
}

} // namespace legged_checks_test
