#pragma once
// Draws a robotic-manipulation plan (docs/domains/manipulation.md) seen from
// above: the table cells, the blocked cells, the obstacles (capsules projected
// on the table) and the rods' goal cells; per state each arm from its shoulder
// through the elbow to the end effector (elbow-up inverse kinematics, as L_rob
// places it, projected on the table plane; dashed red when L_rob fails), the
// end effectors (ringed when holding a rod) and the rods (red when L_pay fails).
#include <algorithm>
#include <string>
#include <vector>

#include "manipulation/domain.hpp"

#include "history.hpp"
#include "scene.hpp"

namespace hybrid::render {

namespace detail {
inline point on_table(const Eigen::Vector3d& p) { return {p.x(), p.y()}; }

inline std::vector<point> rod_segment(const manipulation::instance& in, int o, manipulation::cell first) {
    const manipulation::cell off = manipulation::offset_of(in.rods[o]);
    return {on_table(in.point(first)), on_table(in.point({first.x + off.x, first.y + off.y}))};
}

inline frame manipulation_frame(const manipulation::instance& in, const state_reader<manipulation::domain>& s) {
    frame f;
    const int rods = static_cast<int>(in.rods.size());
    for (int o = 0; o < rods; ++o) {
        const manipulation::cell first = in.cell_at(s.value<manipulation::rod_at>(o));
        const manipulation::cell off = manipulation::offset_of(in.rods[o]);
        const bool clear = manipulation::payload_clear(in, first, {first.x + off.x, first.y + off.y});
        f.shapes.push_back(polyline(rod_segment(in, o, first), clear ? "rod" : "rod fail", 0.6 * in.geo.cell));
    }
    const manipulation::cell ee[2] = {in.cell_at(s.value<manipulation::ee_at>(0)),
                                      in.cell_at(s.value<manipulation::ee_at>(1))};
    const bool arms_ok = manipulation::robots_clear(in, ee[0], ee[1]);
    for (int r = 0; r < 2; ++r) {
        const std::string robot = " r" + std::to_string(r);
        const point shoulder = on_table(in.robots[r].shoulder), hand = on_table(in.point(ee[r]));
        if (auto pose = manipulation::reach(in, r, ee[r])) {
            f.shapes.push_back(polyline({shoulder, on_table(pose->elbow), hand},
                                        "arm" + robot + (arms_ok ? "" : " fail"), arms_ok ? 0.25 * in.geo.cell : 0));
            f.shapes.push_back(circle(on_table(pose->elbow), 0.15 * in.geo.cell, "joint"));
        } else {
            f.shapes.push_back(polyline({shoulder, hand}, "arm fail"));
        }
        bool holding = false;
        for (int o = 0; o < rods; ++o) holding = holding || s.holds<manipulation::holding>(r, o);
        f.shapes.push_back(circle(hand, 0.26 * in.geo.cell, "ee" + robot + (holding ? " holding" : "")));
        f.shapes.push_back(text(hand, std::to_string(r), "label"));
    }
    return f;
}
} // namespace detail

/// The scene of plan `p` of instance `in` (lowered as `g`).
inline scene manipulation_scene(const manipulation::instance& in, const model::ground_problem& g, const plan& p) {
    scene sc;
    sc.title = "manipulation" + (in.name.empty() ? std::string() : " " + in.name) + ": " +
               std::to_string(p.steps.size()) + " steps";
    const double c = in.geo.cell;
    view& v = sc.area;
    v = {-c, -c, (in.width - 0.5) * c, (in.height - 0.5) * c, 1};
    for (const auto& r : in.robots) { // the shoulders sit beside the table
        v.min_x = std::min(v.min_x, r.shoulder.x() - c), v.max_x = std::max(v.max_x, r.shoulder.x() + c);
        v.min_y = std::min(v.min_y, r.shoulder.y() - c), v.max_y = std::max(v.max_y, r.shoulder.y() + c);
    }
    v.scale = 40 / c;
    for (int x = 0; x < in.width; ++x)
        for (int y = 0; y < in.height; ++y)
            sc.background.push_back(
                square(detail::on_table(in.point({x, y})), c, in.is_blocked({x, y}) ? "blocked" : "cell"));
    for (int x = 0; x < in.width; ++x) sc.background.push_back(text({x * c, -0.75 * c}, std::to_string(x), "axis"));
    for (int y = 0; y < in.height; ++y) sc.background.push_back(text({-0.75 * c, y * c}, std::to_string(y), "axis"));
    for (const auto& o : in.obstacles) {
        const point p = detail::on_table(o.p), q = detail::on_table(o.q);
        if (p.x == q.x && p.y == q.y)
            sc.background.push_back(circle(p, o.radius, "obstacle"));
        else
            sc.background.push_back(polyline({p, q}, "obstacle", 2 * o.radius));
    }
    for (int o = 0; o < static_cast<int>(in.rods.size()); ++o)
        for (auto cell : in.rods[o].goal)
            sc.background.push_back(square(detail::on_table(in.point(cell)), 0.8 * c, "rod-goal"));
    for (const auto& r : in.robots) sc.background.push_back(circle(detail::on_table(r.shoulder), 0.2 * c, "shoulder"));
    sc.legend = {"grey: blocked cells; purple: obstacles seen from above; dashed brown squares: the rods' goal cells",
                 "arms 0 (blue) and 1 (orange), not to width: shoulder (black), elbow (white dot, elbow-up inverse "
                 "kinematics, seen from above), end effector; dashed red when L_rob fails",
                 "brown bars: rods (red when L_pay fails); a ringed end effector holds a rod"};
    const model::layout<manipulation::domain> lay(in);
    const auto states = history_of(g, p);
    for (std::size_t k = 0; k < states.size(); ++k) {
        sc.frames.push_back(detail::manipulation_frame(in, state_reader<manipulation::domain>(lay, states[k])));
        sc.frames.back().caption = step_caption(g, p, k);
    }
    return sc;
}

} // namespace hybrid::render
