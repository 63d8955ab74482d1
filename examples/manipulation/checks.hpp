#pragma once
// The manipulation domain's two low-level checks (docs/domains/manipulation.md), per
// input and as one batch computing the whole input space for Pre.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <hybrid/geometry/segment_distance.hpp>
#include <hybrid/geometry/two_link_ik.hpp>

#include "instance.hpp"

namespace manipulation {

/// One arm placed by elbow-up inverse kinematics: links shoulder–elbow and elbow–hand.
struct arm_pose {
    Eigen::Vector3d shoulder, elbow, hand;
};

/// Robot `r`'s arm with its end effector over cell `c`, or nullopt when unreachable.
inline std::optional<arm_pose> reach(const instance& in, int r, cell c) {
    const Eigen::Vector3d& s = in.robots[r].shoulder;
    const Eigen::Vector3d p = in.point(c);
    const auto elbow = hybrid::geometry::elbow_up(s, p, in.geo.upper_arm, in.geo.forearm);
    if (!elbow) return std::nullopt;
    return arm_pose{s, *elbow, p};
}

/// Whether two placed arms keep every pair of links (one from each) more than
/// 2·link_radius apart.
inline bool arms_clear(const arm_pose& a, const arm_pose& b, double link_radius) {
    using hybrid::geometry::segment_distance;
    const double clearance = 2 * link_radius;
    return segment_distance(a.shoulder, a.elbow, b.shoulder, b.elbow) > clearance &&
           segment_distance(a.shoulder, a.elbow, b.elbow, b.hand) > clearance &&
           segment_distance(a.elbow, a.hand, b.shoulder, b.elbow) > clearance &&
           segment_distance(a.elbow, a.hand, b.elbow, b.hand) > clearance;
}

/// Whether the rod on segment a–b keeps more than rod_radius + radius from `o`'s axis.
inline bool rod_clear_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double rod_radius, const obstacle& o) {
    return hybrid::geometry::segment_distance(a, b, o.p, o.q) > rod_radius + o.radius;
}

/// L_rob: both end effectors reachable (robot 0 over `ee0`, robot 1 over `ee1`) and the
/// two arms clear of each other.
inline bool robots_clear(const instance& in, cell ee0, cell ee1) {
    const auto a = reach(in, 0, ee0);
    if (!a) return false;
    const auto b = reach(in, 1, ee1);
    return b && arms_clear(*a, *b, in.geo.link_radius);
}

/// L_pay: the rod from cell `a` to cell `b` clear of every obstacle.
inline bool payload_clear(const instance& in, cell a, cell b) {
    const Eigen::Vector3d pa = in.point(a), pb = in.point(b);
    for (const obstacle& o : in.obstacles)
        if (!rod_clear_of(pa, pb, in.geo.rod_radius, o)) return false;
    return true;
}

/// L_pay for a rod whose first cell is `a` and whose second is a + offset: the second
/// cell on the table, and the rod clear of every obstacle.
inline bool rod_clear_at(const instance& in, cell a, cell offset) {
    const cell b{a.x + offset.x, a.y + offset.y};
    return in.inside(b) && payload_clear(in, a, b);
}

/// The whole input space of both checks: `rob[index(ee0) * cells() + index(ee1)]` is
/// robots_clear(ee0, ee1) and `pay[index(a) * cells() + index(b)]` is payload_clear(a, b),
/// 1 or 0. In x-major index order this is the line order of tests/data/reference/tables.
struct check_tables {
    std::vector<std::uint8_t> rob, pay;
};

/// L_rob on all (W·H)² inputs, in check_tables::rob's order. Each arm's inverse
/// kinematics is computed once per cell, not once per pair; the per-pair work is the
/// same arithmetic as robots_clear, so the answers are identical.
inline std::vector<std::uint8_t> robots_table(const instance& in) {
    const int n = in.cells();
    std::vector<std::optional<arm_pose>> arm0(n), arm1(n);
    for (int i = 0; i < n; ++i) {
        arm0[i] = reach(in, 0, in.cell_at(i));
        arm1[i] = reach(in, 1, in.cell_at(i));
    }
    std::vector<std::uint8_t> rob(std::size_t(n) * n);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k)
            rob[std::size_t(i) * n + k] = arm0[i] && arm1[k] && arms_clear(*arm0[i], *arm1[k], in.geo.link_radius);
    return rob;
}

/// L_pay of one rod shape on every cell: `out[index(a)]` is rod_clear_at(a, offset).
/// W·H inputs, where L_pay's whole pair table has (W·H)².
inline std::vector<std::uint8_t> payload_table(const instance& in, cell offset) {
    std::vector<std::uint8_t> out(in.cells());
    for (int i = 0; i < in.cells(); ++i) out[i] = rod_clear_at(in, in.cell_at(i), offset);
    return out;
}

/// Both tables in one pass, 2·(W·H)² inputs (each cell's point computed once).
inline check_tables precompute_tables(const instance& in) {
    const int n = in.cells();
    std::vector<Eigen::Vector3d> points(n);
    for (int i = 0; i < n; ++i) points[i] = in.point(in.cell_at(i));
    check_tables t;
    t.rob = robots_table(in);
    t.pay.resize(std::size_t(n) * n);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
            bool clear = true;
            for (const obstacle& o : in.obstacles)
                if (!(clear = rod_clear_of(points[i], points[k], in.geo.rod_radius, o))) break;
            t.pay[std::size_t(i) * n + k] = clear;
        }
    return t;
}

} // namespace manipulation
