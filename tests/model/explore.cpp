// model/explore.hpp: the breadth-first plan counts against a depth-first walk
// that tries every subset of actions at every step (no pruning at all).
#include <catch2/catch.hpp>

#include <hybrid/model/explore.hpp>

#include "support/toy_domain.hpp"
#include "tutorial/fetch.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace explore_test {
using namespace hybrid::model;

namespace {
/// Plans of makespan n by trying all 2^num_actions action sets in every state.
std::uint64_t count_by_subsets(const ground_problem& g, const state& s, int n,
                               const std::function<bool(const state&)>& keep) {
    simulator sim(g);
    if (n == 0) return sim.goal_holds(s) ? 1 : 0;
    std::uint64_t total = 0;
    for (std::uint32_t mask = 0; mask < (1u << g.num_actions); ++mask) {
        std::vector<std::int32_t> acts;
        for (std::int32_t a = 0; a < g.num_actions; ++a)
            if (mask >> a & 1u) acts.push_back(a);
        if (sim.refuse_step(s, acts)) continue;
        auto next = sim.successor(s, acts);
        if (!next || sim.refuse_state(*next) || !keep(*next)) continue;
        total += count_by_subsets(g, *next, n - 1, keep);
    }
    return total;
}

template <class D>
std::function<bool(const state&)> passes_checks(const typename D::instance& in, const ground_problem& g) {
    return [&in, &g](const state& s) {
        std::vector<int> v;
        for (const auto& c : g.checks) {
            if (!applies(c, s)) continue;
            read_inputs(c, s, v);
            if (!evaluate_check<D>(in, c.kind, c.object, v)) return false;
        }
        return true;
    };
}
const std::function<bool(const state&)> anything = [](const state&) { return true; };
} // namespace

TEST_CASE("explore: valid_steps lists exactly the action sets the simulator accepts") {
    toy::instance in{.cells = 3};
    auto g = lower<toy::domain>(in);
    simulator sim(g);
    for (int at = 0; at < 3; ++at)
        for (int lamps = 0; lamps < 8; ++lamps) {
            state s(6, false);
            for (int l = 0; l < 3; ++l) s[l] = lamps >> l & 1;
            s[3 + at] = true;
            std::vector<std::vector<std::int32_t>> by_subsets;
            for (std::uint32_t mask = 0; mask < (1u << g.num_actions); ++mask) {
                std::vector<std::int32_t> acts;
                for (std::int32_t a = 0; a < g.num_actions; ++a)
                    if (mask >> a & 1u) acts.push_back(a);
                if (!sim.refuse_step(s, acts) && sim.successor(s, acts)) by_subsets.push_back(acts);
            }
            auto steps = valid_steps(sim, s);
            std::sort(steps.begin(), steps.end());
            std::sort(by_subsets.begin(), by_subsets.end());
            CHECK(steps == by_subsets);
        }
}

TEST_CASE("explore: plan counts of the toy domain, with and without its checks") {
    for (int cells : {2, 3})
        for (int n = 0; n <= 4; ++n) {
            toy::instance in{.cells = cells, .max_on = cells - 1, .forbidden = 1};
            auto g = lower<toy::domain>(in);
            CAPTURE(cells, n);
            CHECK(count_plans(g, n) == count_by_subsets(g, g.initial, n, anything));
            auto keep = passes_checks<toy::domain>(in, g);
            CHECK(count_plans(g, n, keep) == count_by_subsets(g, g.initial, n, keep));
        }
    // Hand count: two cells, all lamps on in two steps. Step 0 must be
    // toggle(0) move(R) (jump(1) is never applicable), step 1 toggle(1) alone,
    // with move(L) or with jump(0): 3 plans. With one step: none.
    toy::instance two{.cells = 2};
    auto g = lower<toy::domain>(two);
    CHECK(count_plans(g, 1) == 0);
    CHECK(count_plans(g, 2) == 3);
}

TEST_CASE("explore: plan counts of the tutorial domain") {
    fetch::instance in;
    in.width = 3, in.height = 2;
    in.base = in.cell(0, 0), in.hand = in.cell(1, 0), in.cup = in.cell(1, 1), in.goal = in.cell(2, 1);
    auto g = lower<fetch::domain>(in);
    for (int n = 0; n <= 5; ++n) {
        CAPTURE(n);
        CHECK(count_plans(g, n) == count_by_subsets(g, g.initial, n, anything));
        auto keep = passes_checks<fetch::domain>(in, g);
        CHECK(count_plans(g, n, keep) == count_by_subsets(g, g.initial, n, keep));
    }
    CHECK(count_plans(g, 3) == 0); // grasp, reach, release at least, then the cup is one cell short
    CHECK(count_plans(g, 4) > 0);
}

TEST_CASE("explore: broken_implied finds the first reachable state that breaks an implied clause") {
    toy::instance in{.cells = 3, .start = 0};
    auto g = lower<toy::domain>(in);
    simulator sim(g);
    // The robot's position has exactly one value in every state: a clause that holds.
    g.implied.push_back({g.state(3), g.state(4), g.state(5)});
    CHECK(!broken_implied(g, 20));
    // Lamp 2 stays off: false once the robot is on cell 2 (a jump cannot get there:
    // it skips the last cell) and toggles it, two moves and a toggle from S0.
    g.implied.push_back({g.state(2, false)});
    CHECK(!broken_implied(g, 2));
    const auto broken = broken_implied(g, 3);
    REQUIRE(broken);
    CHECK_THAT(*broken, Catch::Contains(sim.describe(g.implied.back())) && Catch::Contains("3 steps from S0"));
}

} // namespace explore_test
