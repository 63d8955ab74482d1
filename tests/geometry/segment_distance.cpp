#include <hybrid/geometry/segment_distance.hpp>

#include <catch2/catch.hpp>

#include <cmath>

// A namespace per file: the folder's tests build as one unit.
namespace segment_distance_test {
using hybrid::geometry::capsule;
using hybrid::geometry::capsule_distance;
using hybrid::geometry::capsules_intersect;
using hybrid::geometry::closest_points;
using hybrid::geometry::segment_distance;
using V = Eigen::Vector3d;

TEST_CASE("crossing segments have distance zero", "[geometry][segment_distance]") {
    const auto r = closest_points(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0), V(0, 1, 0));
    CHECK(r.distance_squared == 0.0);
    CHECK(r.s == Approx(0.5));
    CHECK(r.t == Approx(0.5));
}

TEST_CASE("skew segments: closest points in the interiors", "[geometry][segment_distance]") {
    // AB along x at z = 0, CD along y at z = 2: the common perpendicular has length 2.
    const auto r = closest_points(V(-1, 0, 0), V(1, 0, 0), V(0.5, -1, 2), V(0.5, 1, 2));
    CHECK(std::sqrt(r.distance_squared) == Approx(2.0));
    CHECK(r.on_ab.isApprox(V(0.5, 0, 0)));
    CHECK(r.on_cd.isApprox(V(0.5, 0, 2)));
    // The same lines, but CD moved so that its closest point is clamped to an end.
    CHECK(segment_distance(V(-1, 0, 0), V(1, 0, 0), V(3, -1, 2), V(3, 1, 2)) == Approx(std::sqrt(4.0 + 4.0)));
    CHECK(segment_distance(V(-1, 0, 0), V(1, 0, 0), V(0, 1, 1), V(0, 3, 1)) == Approx(std::sqrt(2.0)));
}

TEST_CASE("parallel segments", "[geometry][segment_distance]") {
    // Overlapping in projection: the distance between the lines.
    CHECK(segment_distance(V(0, 0, 0), V(2, 0, 0), V(1, 1, 0), V(3, 1, 0)) == Approx(1.0));
    // Disjoint in projection: end to end.
    CHECK(segment_distance(V(0, 0, 0), V(1, 0, 0), V(3, 1, 0), V(4, 1, 0)) == Approx(std::sqrt(5.0)));
    // Antiparallel.
    CHECK(segment_distance(V(0, 0, 0), V(1, 0, 0), V(4, 1, 0), V(3, 1, 0)) == Approx(std::sqrt(5.0)));
    const auto r = closest_points(V(0, 0, 0), V(2, 0, 0), V(1, 1, 0), V(3, 1, 0));
    CHECK(r.s >= 0.0);
    CHECK(r.s <= 1.0);
    CHECK(r.t >= 0.0);
    CHECK(r.t <= 1.0);
}

TEST_CASE("collinear overlapping and collinear disjoint segments", "[geometry][segment_distance]") {
    CHECK(segment_distance(V(0, 0, 0), V(2, 0, 0), V(1, 0, 0), V(3, 0, 0)) == 0.0);
    CHECK(segment_distance(V(0, 0, 0), V(4, 0, 0), V(1, 0, 0), V(2, 0, 0)) == 0.0);
    CHECK(segment_distance(V(0, 0, 0), V(1, 0, 0), V(3, 0, 0), V(5, 0, 0)) == Approx(2.0));
}

TEST_CASE("touching segments", "[geometry][segment_distance]") {
    // End to end, and an end on the other's interior (a T).
    CHECK(segment_distance(V(0, 0, 0), V(1, 0, 0), V(1, 0, 0), V(1, 5, 3)) == 0.0);
    CHECK(segment_distance(V(0, 0, 0), V(2, 0, 0), V(1, 0, 0), V(1, 3, 0)) == 0.0);
}

TEST_CASE("degenerate segments: point to segment, point to point", "[geometry][segment_distance]") {
    // AB a point.
    CHECK(segment_distance(V(1, 1, 0), V(1, 1, 0), V(0, 0, 0), V(2, 0, 0)) == Approx(1.0));
    CHECK(segment_distance(V(5, 1, 0), V(5, 1, 0), V(0, 0, 0), V(2, 0, 0)) == Approx(std::sqrt(10.0)));
    // CD a point.
    CHECK(segment_distance(V(0, 0, 0), V(2, 0, 0), V(1, 0, 3), V(1, 0, 3)) == Approx(3.0));
    CHECK(segment_distance(V(0, 0, 0), V(2, 0, 0), V(-3, 4, 0), V(-3, 4, 0)) == Approx(5.0));
    // Both points.
    CHECK(segment_distance(V(1, 2, 3), V(1, 2, 3), V(4, 6, 3), V(4, 6, 3)) == Approx(5.0));
    CHECK(segment_distance(V(1, 2, 3), V(1, 2, 3), V(1, 2, 3), V(1, 2, 3)) == 0.0);
    // A point on the segment.
    CHECK(segment_distance(V(1, 0, 0), V(1, 0, 0), V(0, 0, 0), V(2, 0, 0)) == 0.0);
}

TEST_CASE("distance is symmetric in the two segments", "[geometry][segment_distance]") {
    const V a(0.1, 0.2, 0.3), b(1.1, -0.4, 0.9), c(0.5, 0.5, -0.2), d(-0.7, 1.3, 0.4);
    CHECK(segment_distance(a, b, c, d) == Approx(segment_distance(c, d, a, b)));
    CHECK(segment_distance(a, b, c, d) == Approx(segment_distance(b, a, d, c)));
}

TEST_CASE("capsules", "[geometry][segment_distance]") {
    const capsule x{V(0, 0, 0), V(1, 0, 0), 0.25};
    const capsule y{V(0, 1, 0), V(1, 1, 0), 0.25};
    CHECK(capsule_distance(x, y) == Approx(0.5));
    CHECK_FALSE(capsules_intersect(x, y));
    CHECK(capsules_intersect(x, capsule{V(0, 1, 0), V(1, 1, 0), 0.75})); // touching
    CHECK(capsules_intersect(x, capsule{V(0, 1, 0), V(1, 1, 0), 0.8}));  // overlapping
    CHECK(capsule_distance(x, capsule{V(0, 1, 0), V(1, 1, 0), 0.8}) < 0.0);
}

} // namespace segment_distance_test
