#pragma once
// Draws a legged-locomotion plan (docs/domains/legged.md): the grid with its
// blocked cells and the goal; per state the legs (filled when grounded), the
// support polygon of the grounded legs (green when the CM is strictly inside,
// red when not), the body lines from the CM to the feet, the CM and the
// circle of ground points its legs can reach.
#include <cmath>
#include <vector>

#include <array>

#include <hybrid/geometry/support_hull.hpp>

#include "legged/domain.hpp"

#include "history.hpp"
#include "scene.hpp"

namespace hybrid::render {

namespace detail {
inline point at(legged::cell c) { return {double(c.x), double(c.y)}; }

/// The support polygon of the feet, as the library computes it (geometry/support_hull.hpp).
inline std::vector<point> hull_of(const std::vector<legged::cell>& feet) {
    std::vector<std::array<double, 2>> pts;
    for (auto c : feet) pts.push_back({double(c.x), double(c.y)});
    std::vector<point> out;
    for (const auto& p : hybrid::geometry::support_hull(pts)) out.push_back({p[0], p[1]});
    return out;
}

inline frame legged_frame(const legged::instance& in, const state_reader<legged::domain>& s) {
    frame f;
    const legged::cell cm = in.cell_at(s.value<legged::cm_at>());
    std::vector<legged::cell> feet, grounded;
    for (int l = 0; l < 4; ++l) {
        feet.push_back(in.cell_at(s.value<legged::leg_at>(l)));
        if (s.holds<legged::grounded>(l)) grounded.push_back(feet.back());
    }
    const double reach =
        std::sqrt(std::max(0.0, in.geo.leg_length * in.geo.leg_length - in.geo.body_height * in.geo.body_height));
    f.shapes.push_back(circle(at(cm), reach, "reach"));
    if (auto hull = hull_of(grounded); hull.size() >= 3)
        f.shapes.push_back(polygon(std::move(hull), legged::balanced(grounded, cm) ? "support" : "support fail"));
    for (auto c : feet) f.shapes.push_back(polyline({at(cm), at(c)}, "body"));
    for (int l = 0; l < 4; ++l) {
        f.shapes.push_back(circle(at(feet[l]), 0.3, s.holds<legged::grounded>(l) ? "leg grounded" : "leg lifted"));
        f.shapes.push_back(text(at(feet[l]), std::to_string(l), "label"));
    }
    f.shapes.push_back(circle(at(cm), 0.2, "cm"));
    return f;
}
} // namespace detail

/// The scene of plan `p` of instance `in` (lowered as `g`).
inline scene legged_scene(const legged::instance& in, const model::ground_problem& g, const plan& p) {
    scene sc;
    sc.title =
        "legged" + (in.name.empty() ? std::string() : " " + in.name) + ": " + std::to_string(p.steps.size()) + " steps";
    sc.area = {-1.3, -1.3, in.width - 0.5, in.height - 0.5, 48};
    for (int x = 0; x < in.width; ++x)
        for (int y = 0; y < in.height; ++y)
            sc.background.push_back(square({double(x), double(y)}, 1, in.is_blocked({x, y}) ? "blocked" : "cell"));
    sc.background.push_back(square(detail::at(in.goal), 0.9, "goal"));
    for (int x = 0; x < in.width; ++x) sc.background.push_back(text({double(x), -0.9}, std::to_string(x), "axis"));
    for (int y = 0; y < in.height; ++y) sc.background.push_back(text({-0.9, double(y)}, std::to_string(y), "axis"));
    sc.legend = {"grey: blocked cells; dashed green square: the goal of the CM",
                 "blue discs: grounded legs 0-3; white: the lifted leg",
                 "yellow: the CM; dashed circle: where its legs reach the ground (L_leg)",
                 "polygon: support of the grounded legs, green when the CM is strictly inside (L_bal), red when not"};
    const model::layout<legged::domain> lay(in);
    const auto states = history_of(g, p);
    for (std::size_t k = 0; k < states.size(); ++k) {
        sc.frames.push_back(detail::legged_frame(in, state_reader<legged::domain>(lay, states[k])));
        sc.frames.back().caption = step_caption(g, p, k);
    }
    return sc;
}

} // namespace hybrid::render
