#pragma once
// Planar two-link inverse kinematics, elbow up: the elbow of an arm with a spherical
// shoulder, placed in the vertical plane through the shoulder and the target, on the
// upper side of the shoulder–target line. This is the construction of the
// manipulation domain (docs/domains/manipulation.md, L_rob): the elbow lies on the
// circle where the sphere of radius upper_arm around S meets the sphere of radius
// forearm around P (intersection of two circles in that plane).
#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Core>

namespace hybrid::geometry {

/// Below this length of ẑ − (ẑ·u)u the shoulder–target line counts as vertical.
inline constexpr double vertical_tolerance = 1e-12;

/// The elbow position reaching `target` from `shoulder`, or nullopt when unreachable.
///
/// With v = target − shoulder and d = |v|: unreachable when d >= upper_arm + forearm
/// (too far, or exactly stretched) or d <= |upper_arm − forearm| (too close, or exactly
/// folded). Else u = v/d, k = (upper_arm² − forearm² + d²) / (2d) is the distance along u
/// to the elbow's foot, h = sqrt(upper_arm² − k²) its height above the line, and
/// w = normalise(ẑ − (ẑ·u)u) the "up" direction in the vertical plane through u;
/// the elbow is shoulder + k·u + h·w.
///
/// When u is vertical (the target straight above or below the shoulder) that plane is
/// not defined and neither is "elbow up": the target is then treated as unreachable
/// (nullopt), so a check built on this function fails rather than picking an arbitrary
/// elbow.
inline std::optional<Eigen::Vector3d> elbow_up(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& target,
                                               double upper_arm, double forearm) {
    const Eigen::Vector3d v = target - shoulder;
    const double d = v.norm();
    if (d >= upper_arm + forearm || d <= std::abs(upper_arm - forearm)) return std::nullopt;
    const Eigen::Vector3d u = v / d;
    const double k = (upper_arm * upper_arm - forearm * forearm + d * d) / (2 * d);
    // |k| < upper_arm follows from the two tests above; the max only absorbs rounding.
    const double h = std::sqrt(std::max(0.0, upper_arm * upper_arm - k * k));
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = z - z.dot(u) * u;
    const double up_norm = up.norm();
    if (up_norm <= vertical_tolerance) return std::nullopt;
    const Eigen::Vector3d w = up / up_norm;
    return Eigen::Vector3d(shoulder + k * u + h * w);
}

} // namespace hybrid::geometry
