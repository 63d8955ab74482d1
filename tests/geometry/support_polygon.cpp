#include <hybrid/geometry/support_polygon.hpp>

#include <catch2/catch.hpp>

#include <vector>

using hybrid::geometry::strictly_inside_support;
using P = std::array<double, 2>;

namespace {
bool inside(std::vector<P> feet, P point) { return strictly_inside_support(feet, point); }
} // namespace

TEST_CASE("four feet: interior, boundary, vertices, outside", "[geometry][support_polygon]") {
    const std::vector<P> square{{1, 1}, {3, 1}, {1, 3}, {3, 3}}; // not in hull order
    CHECK(inside(square, {2, 2}));
    CHECK(inside(square, {1.5, 2.9}));
    CHECK_FALSE(inside(square, {1, 2}));   // on an edge
    CHECK_FALSE(inside(square, {2, 3}));
    CHECK_FALSE(inside(square, {3, 3}));   // a vertex
    CHECK_FALSE(inside(square, {1, 1}));
    CHECK_FALSE(inside(square, {0, 0}));   // outside
    CHECK_FALSE(inside(square, {4, 2}));
}

TEST_CASE("three feet: a triangle", "[geometry][support_polygon]") {
    const std::vector<P> tri{{0, 0}, {4, 0}, {0, 4}};
    CHECK(inside(tri, {1, 1}));
    CHECK_FALSE(inside(tri, {2, 2}));      // on the hypotenuse
    CHECK_FALSE(inside(tri, {2, 0}));
    CHECK_FALSE(inside(tri, {0, 4}));
    CHECK_FALSE(inside(tri, {3, 3}));
    // Orientation of the input does not matter.
    CHECK(inside({{0, 0}, {0, 4}, {4, 0}}, {1, 1}));
}

TEST_CASE("four feet, one inside the hull of the other three", "[geometry][support_polygon]") {
    const std::vector<P> feet{{0, 0}, {6, 0}, {0, 6}, {1, 1}};
    CHECK(inside(feet, {1, 1}));           // the inner foot is not a hull vertex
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
