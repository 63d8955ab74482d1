// model/reachability: the bounds of analyse_reachability equal those of the plain
// algorithms, written here as the reference, on the benchmark instances and on random
// ground problems: its forward levels (it looks again only at the actions that read a
// variable that gained a value) those of the relaxed planning graph that looks at every
// action in every level; its distances to the goal (an unrestricted effect is one flag)
// those of a breadth-first search over every edge of each variable's projection.
#include <catch2/catch.hpp>

#include <filesystem>
#include <vector>

#include <hybrid/model/lower.hpp>
#include <hybrid/model/reachability.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"
#include "support/random_domain.hpp"

namespace reachability_test {
using namespace hybrid;

namespace {

/// The earliest level of every fact, every action examined in every level.
std::vector<int> plain_levels(const model::ground_problem& g) {
    const model::state_variables vars(g);
    const auto pre = model::detail::own_preconditions(g, vars);
    std::vector<int> earliest(vars.num_facts(), model::unreachable);
    const auto init = vars.values(g.initial);
    for (std::int32_t x = 0; x < vars.size(); ++x) earliest[vars.fact(x, init[x])] = 0;
    auto possible = [&](const model::var_test& t, int level) {
        for (std::int32_t v = 0; v < vars.domain(t.var); ++v)
            if ((v == t.value) == t.eq && earliest[vars.fact(t.var, v)] <= level) return true;
        return false;
    };
    for (int level = 0;; ++level) {
        std::vector<std::int32_t> fresh;
        for (const auto& eff : g.effects) {
            const std::int32_t a = eff.action;
            bool ok = g.enabled[a];
            for (const auto& c : pre[a]) {
                bool any = false;
                for (const auto& t : c) any = any || possible(t, level);
                ok = ok && any;
            }
            for (model::literal l : eff.conditions) ok = ok && possible(vars.test(l), level);
            const auto t = vars.test(eff.target);
            if (ok && t.eq && earliest[vars.fact(t.var, t.value)] == model::unreachable)
                fresh.push_back(vars.fact(t.var, t.value));
        }
        if (fresh.empty()) return earliest;
        for (auto f : fresh) earliest[f] = level + 1;
    }
}

/// The distance of every fact to the goal in its variable's projection, every edge
/// u -> v listed: an effect that sets x = v from any u that the clauses over x alone allow.
std::vector<int> plain_distances(const model::ground_problem& g) {
    const model::state_variables vars(g);
    const auto pre = model::detail::own_preconditions(g, vars);
    std::vector<int> to_goal(vars.num_facts(), model::unreachable);
    auto satisfies = [](std::int32_t u, const std::vector<model::var_test>& clause) {
        for (const auto& c : clause)
            if ((u == c.value) == c.eq) return true;
        return false;
    };
    auto over = [](std::int32_t x, const std::vector<model::var_test>& clause) {
        for (const auto& c : clause)
            if (c.var != x) return false;
        return true;
    };
    for (std::int32_t x = 0; x < vars.size(); ++x) {
        std::vector<std::vector<char>> edge(vars.domain(x), std::vector<char>(vars.domain(x), 0)); // [u][v]
        for (const auto& eff : g.effects) {
            const auto t = vars.test(eff.target);
            if (!g.enabled[eff.action] || !t.eq || t.var != x) continue;
            std::vector<std::vector<model::var_test>> clauses = pre[eff.action];
            for (model::literal l : eff.conditions) clauses.push_back({vars.test(l)});
            for (std::int32_t u = 0; u < vars.domain(x); ++u) {
                bool ok = u != t.value;
                for (const auto& c : clauses) ok = ok && (!over(x, c) || satisfies(u, c));
                if (ok) edge[u][t.value] = 1;
            }
        }
        std::vector<std::int32_t> frontier;
        for (std::int32_t v = 0; v < vars.domain(x); ++v) {
            bool goal = true;
            for (const auto& c : g.goal) {
                std::vector<model::var_test> tests;
                for (model::literal l : c) tests.push_back(vars.test(l));
                goal = goal && (tests.empty() || !over(x, tests) || satisfies(v, tests));
            }
            if (goal) {
                to_goal[vars.fact(x, v)] = 0;
                frontier.push_back(v);
            }
        }
        for (int d = 1; !frontier.empty(); ++d) {
            std::vector<std::int32_t> next;
            for (std::int32_t u = 0; u < vars.domain(x); ++u) {
                if (to_goal[vars.fact(x, u)] != model::unreachable) continue;
                for (auto v : frontier)
                    if (edge[u][v]) {
                        to_goal[vars.fact(x, u)] = d;
                        next.push_back(u);
                        break;
                    }
            }
            frontier = std::move(next);
        }
    }
    return to_goal;
}

/// Both bounds of g against the plain algorithms.
void check_bounds(const model::ground_problem& g) {
    const auto r = model::analyse_reachability(g);
    CHECK(r.earliest == plain_levels(g));
    CHECK(r.to_goal == plain_distances(g));
}

/// Both bounds on every public instance of a domain (the files DOMAIN/instances/PREFIX*.json).
template <class D, class Load> void check_instances(const char* domain, const char* prefix, Load load) {
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(HYBRID_SOURCE_DIR) / "examples" /
                                                             domain / "instances"))
        if (e.path().extension() == ".json" && e.path().filename().string().starts_with(prefix)) {
            CAPTURE(e.path());
            check_bounds(model::lower<D>(load(e.path().string())));
            ++files;
        }
    CHECK(files > 0);
}

} // namespace

TEST_CASE("model/reachability: the bounds are those of the plain algorithms") {
    SECTION("legged") { check_instances<legged::domain>("legged", "ll-", legged::load_instance); }
    SECTION("manipulation") {
        check_instances<manipulation::domain>("manipulation", "rm-", manipulation::load_instance);
    }
    SECTION("random ground problems") {
        int deep = 0; // problems whose graph has more than two levels: not all reached at once
        for (std::uint32_t seed = 1; seed <= 1000; ++seed) {
            CAPTURE(seed);
            const auto g = model::lower<random_domain::domain>(random_domain::random_instance(seed));
            check_bounds(g);
            const auto levels = plain_levels(g);
            int top = 0;
            for (int l : levels)
                if (l != model::unreachable) top = std::max(top, l);
            deep += top > 2;
        }
        CHECK(deep >= 10);
    }
}

} // namespace reachability_test
