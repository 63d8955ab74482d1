#include <hybrid/geometry/support_polygon.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

// A namespace per file: the folder's tests build as one unit.
namespace support_polygon_test {
using hybrid::geometry::strictly_inside_support;
using P = std::array<double, 2>;

namespace {
bool inside(std::vector<P> feet, P point) { return strictly_inside_support(feet, point); }
} // namespace

TEST_CASE("four feet: interior, boundary, vertices, outside", "[geometry][support_polygon]") {
    const std::vector<P> square{{1, 1}, {3, 1}, {1, 3}, {3, 3}}; // not in hull order
    CHECK(inside(square, {2, 2}));
    CHECK(inside(square, {1.5, 2.9}));
    CHECK_FALSE(inside(square, {1, 2})); // on an edge
    CHECK_FALSE(inside(square, {2, 3}));
    CHECK_FALSE(inside(square, {3, 3})); // a vertex
    CHECK_FALSE(inside(square, {1, 1}));
    CHECK_FALSE(inside(square, {0, 0})); // outside
    CHECK_FALSE(inside(square, {4, 2}));
}

TEST_CASE("three feet: a triangle", "[geometry][support_polygon]") {
    const std::vector<P> tri{{0, 0}, {4, 0}, {0, 4}};
    CHECK(inside(tri, {1, 1}));
    CHECK_FALSE(inside(tri, {2, 2})); // on the hypotenuse
    CHECK_FALSE(inside(tri, {2, 0}));
    CHECK_FALSE(inside(tri, {0, 4}));
    CHECK_FALSE(inside(tri, {3, 3}));
    // Orientation of the input does not matter.
    CHECK(inside({{0, 0}, {0, 4}, {4, 0}}, {1, 1}));
}

TEST_CASE("four feet, one inside the hull of the other three", "[geometry][support_polygon]") {
    const std::vector<P> feet{{0, 0}, {6, 0}, {0, 6}, {1, 1}};
    CHECK(inside(feet, {1, 1})); // the inner foot is not a hull vertex
    CHECK(inside(feet, {2, 2}));
    CHECK_FALSE(inside(feet, {3, 3}));
}

TEST_CASE("no interior: fewer than three feet, collinear feet", "[geometry][support_polygon]") {
    CHECK_FALSE(inside({}, {0, 0}));
    CHECK_FALSE(inside({{0, 0}}, {0, 0}));
    CHECK_FALSE(inside({{0, 0}, {2, 2}}, {1, 1}));
    CHECK_FALSE(inside({{0, 0}, {1, 1}, {2, 2}}, {1, 1}));
    CHECK_FALSE(inside({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {1.5, 1.5}));
    CHECK_FALSE(inside({{0, 2}, {1, 2}, {5, 2}, {3, 2}}, {2, 2}));
    CHECK_FALSE(inside({{0, 2}, {1, 2}, {5, 2}, {3, 2}}, {2, 3}));
}

TEST_CASE("duplicate feet", "[geometry][support_polygon]") {
    CHECK_FALSE(inside({{1, 1}, {1, 1}, {1, 1}}, {1, 1}));
    CHECK_FALSE(inside({{1, 1}, {1, 1}, {3, 3}}, {2, 2}));
    CHECK_FALSE(inside({{1, 1}, {1, 1}, {3, 3}, {3, 3}}, {2, 2}));
    CHECK(inside({{0, 0}, {0, 0}, {4, 0}, {0, 4}}, {1, 1}));
    CHECK_FALSE(inside({{0, 0}, {0, 0}, {4, 0}, {0, 4}}, {0, 0}));
}

TEST_CASE("too many feet", "[geometry][support_polygon]") {
    std::vector<P> many;
    for (std::size_t i = 0; i <= hybrid::geometry::max_support_points; ++i)
        many.push_back({double(i % 2 ? 10 : 0), double(i)});
    CHECK_THROWS_AS(inside(many, {5, 5}), hybrid::usage_error);
    many.pop_back();
    CHECK(inside(many, {5, 5}));
}

TEST_CASE("support_hull: the corners of the hull, once each, an interior point left out",
          "[geometry][support_polygon]") {
    using hybrid::geometry::support_hull;
    const std::vector<P> feet{{1, 1}, {3, 1}, {2, 2}, {1, 3}, {3, 3}}; // (2, 2) is inside
    auto hull = support_hull(feet);
    REQUIRE(hull.size() == 4);
    auto sorted = hull;
    std::sort(sorted.begin(), sorted.end());
    CHECK(sorted == std::vector<P>{{1, 1}, {1, 3}, {3, 1}, {3, 3}});
    // Consecutive corners are hull edges: every foot lies on one side of each (clockwise: right or on it).
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const P a = hull[i], b = hull[(i + 1) % hull.size()];
        for (const P& f : feet) CHECK((b[0] - a[0]) * (f[1] - a[1]) - (b[1] - a[1]) * (f[0] - a[0]) <= 0);
    }
    CHECK(support_hull(std::vector<P>{{0, 0}, {2, 0}, {0, 2}}).size() == 3);
    CHECK_THROWS_AS(support_hull(std::vector<P>(17, P{0, 0})), hybrid::usage_error);
}

} // namespace support_polygon_test
