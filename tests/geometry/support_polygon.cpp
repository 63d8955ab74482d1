#include <hybrid/geometry/support_hull.hpp>
#include <hybrid/geometry/support_polygon.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS // Boost 1.74's Boost.Math, as in support_hull.hpp
#endif
#include <boost/geometry/algorithms/within.hpp>

// A namespace per file: the folder's tests build as one unit.
namespace support_polygon_test {
using hybrid::geometry::strictly_inside_support;
using P = std::array<double, 2>;

namespace {
bool inside(std::vector<P> feet, P point) { return strictly_inside_support(feet, point); }

// The independent answer: Boost.Geometry's hull of the feet, then `within` (strict), with
// the hull that has no interior (fewer than three feet, all collinear) containing nothing.
bool inside_by_hull(const std::vector<P>& feet, P point) {
    namespace bg = boost::geometry;
    if (feet.size() < 3) return false;
    bool has_interior = false;
    for (std::size_t i = 1; i < feet.size(); ++i)
        for (std::size_t j = i + 1; j < feet.size(); ++j)
            has_interior = has_interior || (feet[i][0] - feet[0][0]) * (feet[j][1] - feet[0][1]) !=
                                               (feet[i][1] - feet[0][1]) * (feet[j][0] - feet[0][0]);
    if (!has_interior) return false;
    using point_xy = bg::model::d2::point_xy<double>;
    bg::model::multi_point<point_xy> points;
    for (const P& f : feet) points.emplace_back(f[0], f[1]);
    bg::model::ring<point_xy> hull;
    bg::convex_hull(points, hull);
    return bg::within(point_xy(point[0], point[1]), hull);
}
} // namespace

TEST_CASE("the half-plane test answers as Boost.Geometry's hull and within", "[geometry][support_polygon]") {
    // Every placement of up to four feet on a 4x3 grid, against every point of a 6x5
    // grid around it (points outside, on edges, at vertices, inside), as the legged
    // domain's four legs and CM take them.
    std::vector<P> cells;
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 3; ++y) cells.push_back({double(x), double(y)});
    std::size_t cases = 0, insides = 0;
    std::vector<P> feet;
    // One comparison, reported with its input only when the two disagree (there are
    // 678 330 of them); returns Boost.Geometry's answer.
    const auto agrees = [&](const P& point) {
        const bool expected = inside_by_hull(feet, point), got = strictly_inside_support(feet, point);
        if (got != expected) {
            CAPTURE(feet, point);
            CHECK(got == expected);
        }
        return expected;
    };
    const auto against_every_point = [&] {
        for (int x = -1; x < 5; ++x)
            for (int y = -1; y < 4; ++y) {
                ++cases;
                insides += agrees({double(x), double(y)});
            }
    };
    const auto place = [&](auto&& self, std::size_t k) -> void {
        against_every_point();
        if (k == 4) return;
        for (const P& c : cells) {
            feet.push_back(c);
            self(self, k + 1);
            feet.pop_back();
        }
    };
    place(place, 0);
    CHECK(cases == 30 * (1 + 12 + 144 + 1728 + 20736));
    CHECK(insides > cases / 100); // both answers occur (9 840 of them inside)
    // Up to sixteen feet, scattered on a 10x10 grid.
    std::mt19937_64 rng(7);
    for (int round = 0; round < 20000; ++round) {
        feet.clear();
        for (std::size_t k = rng() % 17; k > 0; --k) feet.push_back({double(rng() % 10), double(rng() % 10)});
        agrees({double(rng() % 12) - 1, double(rng() % 12) - 1});
    }
}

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
