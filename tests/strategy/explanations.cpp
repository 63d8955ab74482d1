// Explanations of check failures (model/check_explanation.hpp, the `explain`
// hook): the nogood built from one is smaller than the failing input's, it
// rules out what the explanation covers, and the plans are the same with
// explanations on and off, in Interleaved and in Replan.
#include <catch2/catch.hpp>

#include <set>
#include <span>
#include <string>
#include <vector>

#include <hybrid/planner.hpp>
#include <hybrid/strategy/check_cache.hpp>
#include <hybrid/strategy/explanation_clause.hpp>

#include "support/toy_domain.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace explanations_test {
using namespace hybrid;

namespace {
/// The robot must not stand on the forbidden cell while two lamps or more are
/// on. A failure is explained by the robot's cell and two lit lamps: the other
/// lamps may be on or off.
struct crowd {
    static constexpr std::string_view name = "crowd";
    static void reads(auto& r) {
        r.template read<toy::at>(); // input 0
        for (int c = 0; c < r.template count<toy::cell>(); ++c) r.template read<toy::on>(c);
    }
    static bool feasible(const toy::instance& in, int, std::span<const int> v) {
        int lit = 0;
        for (std::size_t i = 1; i < v.size(); ++i) lit += v[i];
        return !(v[0] == in.forbidden && lit >= 2);
    }
    static void explain(const toy::instance&, int, std::span<const int> v, check_explanation& e) {
        int kept = 0;
        for (std::size_t i = 1; i < v.size(); ++i)
            if (!v[i] || ++kept > 2) e.allow_any(i);
    }
};
/// The same check without the hook.
struct plain_crowd {
    static constexpr std::string_view name = "crowd";
    static void reads(auto& r) { crowd::reads(r); }
    static bool feasible(const toy::instance& in, int o, std::span<const int> v) { return crowd::feasible(in, o, v); }
};

template <class Crowd> struct crowd_domain : toy::domain { using checks = hybrid::list<Crowd, toy::glare>; };
using explained = crowd_domain<crowd>;
using unexplained = crowd_domain<plain_crowd>;

const toy::instance lamps{.cells = 4, .horizon = 7, .max_on = 4, .forbidden = 1};

template <class Planner> std::set<std::string> plans(const toy::instance& in, bool explanations, statistics* stats) {
    Planner p(in);
    solve_options opt{.mode = mode::all};
    opt.check_explanations = explanations;
    auto r = p.solve(opt);
    std::set<std::string> out;
    for (const auto& x : r.plans) {
        CHECK_FALSE(p.validate(x));
        out.insert(canonical(p.problem(), x));
    }
    CHECK(out.size() == r.plans.size());
    if (stats) *stats = r.stats;
    return out;
}
} // namespace

static_assert(explained_check<crowd, toy::instance> && !explained_check<plain_crowd, toy::instance>);

TEST_CASE("an explained failure gives a smaller nogood that covers what it explains") {
    const auto g = model::lower<explained>(lamps);
    statistics stats;
    stats.checks.resize(g.check_names.size());
    strategy::check_cache<explained> cache(lamps, g, stats);
    const std::int32_t c = 0; // the crowd check (not split)
    REQUIRE(g.checks[c].kind == 0);
    REQUIRE(cache.explains(c));
    const std::vector<int> failing{1, 1, 1, 1, 0}; // on cell 1 with lamps 0..2 on
    REQUIRE_FALSE(cache.feasible(c, failing));
    const auto& e = cache.explanation(c, failing);
    CHECK(e.covers(failing));
    CHECK(e.count(0) == 1);
    CHECK(e.count(1) == 1);
    CHECK(e.count(2) == 1);
    CHECK(e.any(3));
    CHECK(e.any(4));
    std::vector<model::literal> clause;
    strategy::explanation_clause(
        g.checks[c], e, failing, [](model::literal) { return true; }, clause);
    CHECK(clause.size() == 3); // not at 1, not on(0), not on(1): instead of five literals
    // Every input the explanation covers fails.
    for (int two = 0; two < 2; ++two)
        for (int three = 0; three < 2; ++three)
            CHECK_FALSE(crowd::feasible(lamps, 0, std::vector<int>{1, 1, 1, two, three}));
    // The same failure without the hook: the failing input itself.
    strategy::check_cache<unexplained> plain(lamps, g, stats);
    CHECK_FALSE(plain.explains(c));
    const auto& whole = plain.explanation(c, failing);
    for (std::size_t i = 0; i < failing.size(); ++i) CHECK(whole.count(i) == 1);
}

TEST_CASE("a value group that allows several values enters the nogood as the others' disjunction") {
    const auto g = model::lower<explained>(lamps);
    const auto& gc = g.checks[0];
    const std::vector<int> failing{1, 1, 1, 0, 0};
    std::vector<std::int32_t> domains;
    for (const auto& x : gc.inputs) domains.push_back(x.domain());
    check_explanation e(domains);
    for (std::size_t i = 0; i < failing.size(); ++i) e.allow(i, failing[i]);
    e.allow(0, 2); // cells 1 and 2 of four
    std::vector<model::literal> clause;
    strategy::explanation_clause(
        gc, e, failing, [](model::literal) { return true; }, clause);
    // at=0 or at=3, then not on(0), on(1), on(2), on(3) as they were.
    REQUIRE(clause.size() == 6);
    CHECK(clause[0] == model::literal{gc.inputs[0].first + 0, false});
    CHECK(clause[1] == model::literal{gc.inputs[0].first + 3, false});
    // Where the disjunction is not all false, the input enters as its value.
    strategy::explanation_clause(
        gc, e, failing, [](model::literal) { return false; }, clause);
    REQUIRE(clause.size() == 5);
    CHECK(clause[0] == model::literal{gc.inputs[0].first + 1, true});
}

TEST_CASE("explanations leave the plans unchanged, with fewer nogoods in Replan") {
    statistics off, on;
    const auto int_off = plans<planner<explained, Interleaved<crowd>, Interleaved<toy::glare>>>(lamps, false, &off);
    const auto int_on = plans<planner<explained, Interleaved<crowd>, Interleaved<toy::glare>>>(lamps, true, &on);
    REQUIRE_FALSE(int_off.empty());
    CHECK(int_on == int_off);
    CHECK(plans<planner<explained, Interleaved<crowd, lookahead::on>, Interleaved<toy::glare>>>(lamps, true, nullptr) ==
          int_off);
    CHECK(plans<planner<unexplained, Interleaved<plain_crowd>, Interleaved<toy::glare>>>(lamps, true, nullptr) ==
          int_off);
    const auto repl_off = plans<planner<explained, Replan<crowd>, Interleaved<toy::glare>>>(lamps, false, &off);
    const auto repl_on = plans<planner<explained, Replan<crowd>, Interleaved<toy::glare>>>(lamps, true, &on);
    CHECK(repl_off == int_off);
    CHECK(repl_on == int_off);
    CHECK(on.checks[0].nogoods < off.checks[0].nogoods);
    CHECK(plans<planner<explained, Replan<crowd, replan_mode::incremental>, Interleaved<toy::glare>>>(
              lamps, true, nullptr) == int_off);
}

} // namespace explanations_test
