#pragma once
// Closest points of two closed 3-D segments, and capsules built on them.
//
// The computation is Ericson, *Real-Time Collision Detection* (2005), §5.1.9
// "Closest Points of Two Line Segments" (ClosestPtSegmentSegment), transcribed in
// double precision with the book's order of operations and clamping, so that two
// implementations following the book agree on every input that is not within
// rounding of a decision threshold.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace hybrid::geometry {

/// The closest points `c1 = a + s·(b − a)` on AB and `c2 = c + t·(d − c)` on CD.
struct segment_closest_points {
    double s = 0, t = 0;          ///< parameters in [0, 1] on AB and on CD
    Eigen::Vector3d on_ab, on_cd; ///< the two closest points
    double distance_squared = 0;  ///< |on_ab − on_cd|²
};

/// A segment whose squared length is at most this is treated as a point (the
/// book's EPSILON); it only guards the divisions by a and e.
inline constexpr double degenerate_length_squared = 1e-12;

/// Ericson §5.1.9: closest points of the closed segments AB and CD. Handles either or
/// both segments degenerating to a point and parallel segments (denominator zero:
/// s = 0, as in the book).
inline segment_closest_points closest_points(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                             const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
    const Eigen::Vector3d d1 = b - a; // direction of AB
    const Eigen::Vector3d d2 = d - c; // direction of CD
    const Eigen::Vector3d r = a - c;
    const double sq_ab = d1.dot(d1); // the book's a
    const double sq_cd = d2.dot(d2); // the book's e
    const double f = d2.dot(r);
    const auto clamp01 = [](double x) { return std::clamp(x, 0.0, 1.0); };

    segment_closest_points out;
    if (sq_ab <= degenerate_length_squared && sq_cd <= degenerate_length_squared) {
        out.on_ab = a; // both segments degenerate into points
        out.on_cd = c;
        out.distance_squared = (a - c).dot(a - c);
        return out;
    }
    if (sq_ab <= degenerate_length_squared) {
        out.s = 0; // AB is a point
        out.t = clamp01(f / sq_cd);
    } else {
        const double cc = d1.dot(r); // the book's c
        if (sq_cd <= degenerate_length_squared) {
            out.t = 0; // CD is a point
            out.s = clamp01(-cc / sq_ab);
        } else {
            const double bb = d1.dot(d2); // the book's b
            const double denom = sq_ab * sq_cd - bb * bb;
            // Not parallel: closest point on line AB to line CD, clamped to AB.
            // Parallel: pick s = 0 (any s gives a closest pair after t is fixed).
            out.s = denom != 0.0 ? clamp01((bb * f - cc * sq_cd) / denom) : 0.0;
            out.t = (bb * out.s + f) / sq_cd;
            // t outside [0, 1]: clamp it and recompute s for the clamped t.
            if (out.t < 0.0) {
                out.t = 0.0;
                out.s = clamp01(-cc / sq_ab);
            } else if (out.t > 1.0) {
                out.t = 1.0;
                out.s = clamp01((bb - cc) / sq_ab);
            }
        }
    }
    out.on_ab = a + d1 * out.s;
    out.on_cd = c + d2 * out.t;
    out.distance_squared = (out.on_ab - out.on_cd).dot(out.on_ab - out.on_cd);
    return out;
}

/// The smallest Euclidean distance between a point of AB and a point of CD.
inline double segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                               const Eigen::Vector3d& d) {
    return std::sqrt(closest_points(a, b, c, d).distance_squared);
}

/// The points within `radius` of the segment p–q.
struct capsule {
    Eigen::Vector3d p, q;
    double radius = 0;
};

/// Distance between the surfaces of two capsules; negative when they overlap.
inline double capsule_distance(const capsule& x, const capsule& y) {
    return segment_distance(x.p, x.q, y.p, y.q) - (x.radius + y.radius);
}

/// Whether two closed capsules share a point: `dist(axes) <= r1 + r2`. Touching counts
/// as intersecting, so "clear" in the domains (`dist > r1 + r2`) is its negation.
inline bool capsules_intersect(const capsule& x, const capsule& y) {
    return !(segment_distance(x.p, x.q, y.p, y.q) > x.radius + y.radius);
}

} // namespace hybrid::geometry
