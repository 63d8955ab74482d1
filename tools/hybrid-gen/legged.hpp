#pragma once
// A random legged instance (docs/domains/legged.md): blocked cells, the CM, four
// legs that pass both checks around it, and a goal at a given distance.
#include <algorithm>
#include <array>
#include <cstdlib>
#include <optional>
#include <vector>

#include "draw.hpp"
#include "legged/checks.hpp"
#include "legged/instance.hpp"
#include "random.hpp"

namespace hybrid_gen {

struct legged_params {
    int width = 10, height = 10;
    double density = 0.2; ///< probability that a cell is blocked
    range distance{2, 4}; ///< Chebyshev distance from the CM's cell to the goal
};

/// Whether some three or four of `cells` balance a CM over `cm`, trying every
/// choice. (Four may balance it where no three do: the CM on a diagonal.)
inline bool can_stand(const std::vector<legged::cell>& cells, legged::cell cm) {
    const std::size_t n = cells.size();
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            for (std::size_t c = b + 1; c < n; ++c) {
                if (legged::balanced(std::array{cells[a], cells[b], cells[c]}, cm)) return true;
                for (std::size_t d = c + 1; d < n; ++d)
                    if (legged::balanced(std::array{cells[a], cells[b], cells[c], cells[d]}, cm)) return true;
            }
    return false;
}

/// The free cells within a leg's reach of a CM over `cm`.
inline std::vector<legged::cell> cells_in_reach(const legged::instance& in, legged::cell cm) {
    std::vector<legged::cell> near;
    for (int i = 0; i < in.cells(); ++i)
        if (const auto c = in.cell_at(i); !in.is_blocked(c) && legged::leg_in_reach(in.geo, c, cm)) near.push_back(c);
    return near;
}

/// Whether the CM can travel from its cell to the goal by king moves through cells
/// over which three or four free cells in reach can balance it (as the grounded legs
/// of every state of a plan do): a necessary condition for a plan, cheap next to a
/// proof that there is none.
inline bool stance_path_exists(const legged::instance& in) {
    std::vector<char> seen(in.cells(), 0);
    std::vector<legged::cell> frontier{in.cm};
    seen[in.index(in.cm)] = 1;
    while (!frontier.empty()) {
        const legged::cell c = frontier.back();
        frontier.pop_back();
        if (c == in.goal) return true;
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
                const legged::cell n{c.x + dx, c.y + dy};
                if (!in.inside(n) || seen[in.index(n)]) continue;
                seen[in.index(n)] = 1;
                if (can_stand(cells_in_reach(in, n), n)) frontier.push_back(n);
            }
    }
    return false;
}

/// One draw, with horizon 0; nullopt when it has no valid initial state (no four
/// free cells in reach that balance the CM), no goal cell at the distance drawn, or
/// no plan can exist (stance_path_exists).
inline std::optional<legged::instance> draw_legged(const legged_params& p, random& rng) {
    legged::instance in;
    in.width = p.width, in.height = p.height;
    for (int i = 0; i < in.cells(); ++i)
        if (rng.chance(p.density)) in.blocked.push_back(in.cell_at(i));
    // A CM over the grid's border is never strictly inside the legs' hull.
    if (in.width < 3 || in.height < 3) return std::nullopt;
    const auto interior = [&](legged::cell c) {
        return 0 < c.x && c.x < in.width - 1 && 0 < c.y && c.y < in.height - 1;
    };
    in.cm = {rng.between(1, in.width - 2), rng.between(1, in.height - 2)};

    std::vector<legged::cell> near = cells_in_reach(in, in.cm);
    if (near.size() < in.legs.size()) return std::nullopt;
    bool balanced = false;
    for (int attempt = 0; attempt < 50 && !balanced; ++attempt) {
        rng.shuffle(near.begin(), near.end());
        std::copy_n(near.begin(), in.legs.size(), in.legs.begin());
        balanced = legged::balanced(in.legs, in.cm);
    }
    if (!balanced) return std::nullopt;

    const int d = rng.between(p.distance.lo, p.distance.hi);
    std::vector<legged::cell> goals;
    for (int i = 0; i < in.cells(); ++i)
        if (const auto c = in.cell_at(i);
            interior(c) && std::max(std::abs(c.x - in.cm.x), std::abs(c.y - in.cm.y)) == d)
            goals.push_back(c);
    if (goals.empty()) return std::nullopt;
    in.goal = goals[rng.between(0, int(goals.size()) - 1)];
    if (!stance_path_exists(in)) return std::nullopt;
    return in;
}

} // namespace hybrid_gen
