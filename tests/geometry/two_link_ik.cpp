#include <hybrid/geometry/two_link_ik.hpp>

#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

// A namespace per file: the folder's tests build as one unit.
namespace two_link_ik_test {
using hybrid::geometry::elbow_up;
using V = Eigen::Vector3d;

namespace {
// Height of the elbow above the shoulder–target line, in the vertical plane.
double height_above_line(const V& s, const V& p, const V& e) {
    const V u = (p - s).normalized();
    const V foot = s + (e - s).dot(u) * u;
    const V z = V::UnitZ();
    const V w = (z - z.dot(u) * u).normalized();
    return (e - foot).dot(w);
}
} // namespace

TEST_CASE("reachable target: link lengths are preserved", "[geometry][two_link_ik]") {
    const V s(-0.3, 0.5, 0.35);
    for (const V& p : {V(0.5, 0.5, 0.05), V(0.2, 0.1, 0.05), V(1.0, 0.9, 0.05), V(0.1, 0.6, 0.8)}) {
        const auto e = elbow_up(s, p, 0.8, 0.8);
        REQUIRE(e);
        CHECK((*e - s).norm() == Approx(0.8));
        CHECK((p - *e).norm() == Approx(0.8));
        CHECK(height_above_line(s, p, *e) > 0.0);
    }
    // Unequal links.
    const auto e = elbow_up(V(0, 0, 0), V(1, 0, 0), 0.9, 0.5);
    REQUIRE(e);
    CHECK(e->norm() == Approx(0.9));
    CHECK((V(1, 0, 0) - *e).norm() == Approx(0.5));
}

TEST_CASE("elbow up: above the shoulder-target line, in the vertical plane", "[geometry][two_link_ik]") {
    // Horizontal reach along x: the elbow is straight above the midpoint.
    const auto e = elbow_up(V(0, 0, 0), V(1, 0, 0), 1.0, 1.0);
    REQUIRE(e);
    CHECK(e->x() == Approx(0.5));
    CHECK(e->y() == Approx(0.0).margin(1e-15));
    CHECK(e->z() == Approx(std::sqrt(0.75)));
    // Reaching down and sideways: the elbow stays in the vertical plane through S and P.
    const V s(0, 0, 1), p(0.6, 0.8, 0);
    const auto e2 = elbow_up(s, p, 1.0, 1.0);
    REQUIRE(e2);
    const V normal = (p - s).cross(V::UnitZ());
    CHECK((*e2 - s).dot(normal) == Approx(0.0).margin(1e-12));
    CHECK(height_above_line(s, p, *e2) > 0.0);
    CHECK(e2->z() > 0.5); // above the midpoint of the (descending) line
}

TEST_CASE("reach boundaries are unreachable", "[geometry][two_link_ik]") {
    const V s(0, 0, 0);
    CHECK_FALSE(elbow_up(s, V(2.0, 0, 0), 1.0, 1.0)); // d == upper + fore: stretched
    CHECK_FALSE(elbow_up(s, V(2.5, 0, 0), 1.0, 1.0)); // too far
    CHECK(elbow_up(s, V(1.999, 0, 0), 1.0, 1.0));
    CHECK_FALSE(elbow_up(s, V(0.4, 0, 0), 0.9, 0.5)); // d == |upper - fore|: folded
    CHECK_FALSE(elbow_up(s, V(0.3, 0, 0), 0.9, 0.5)); // too close
    CHECK(elbow_up(s, V(0.41, 0, 0), 0.9, 0.5));
    CHECK_FALSE(elbow_up(s, s, 1.0, 1.0)); // d == 0 == |upper - fore|
}

TEST_CASE("a vertical shoulder-target line is unreachable", "[geometry][two_link_ik]") {
    CHECK_FALSE(elbow_up(V(0, 0, 1), V(0, 0, 0), 0.8, 0.8));
    CHECK_FALSE(elbow_up(V(0, 0, 0), V(0, 0, 1), 0.8, 0.8));
    CHECK(elbow_up(V(0, 0, 1), V(1e-3, 0, 0), 0.8, 0.8));
}

} // namespace two_link_ik_test
