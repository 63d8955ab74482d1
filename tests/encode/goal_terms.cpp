// model/goal_terms.hpp and encode/goal_terms.hpp: a goal bound written as a sum of
// terms is tabulated as its terms say; on every state of a toy domain the clauses
// give exactly one value to the new variables, "sum >= j" as the terms add up
// (computed here by hand); the SAT search keeps the same plans with the bound's
// clauses as without (a toy bound under every strategy of one check, legged on the
// tiny instances and ll-01..ll-03); bad terms get errors that name them.
#include <catch2/catch.hpp>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <hybrid/model/goal_terms.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"
#include "support/data.hpp"
#include "support/planning.hpp"
#include "support/toy_domain.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace goal_terms_test {
using namespace hybrid;

/// Toy terms with several values and a read_when input, for the encoding alone.
struct lamp_off {
    using per = toy::cell;
    static void reads(auto& r, int c) { r.template read<toy::on>(c); }
    static int steps(const toy::instance&, int, std::span<const int> v) { return v[0] ? 0 : 1; }
};
struct weight_of_cell { // 0, 2, 1, 0, ...
    static void reads(auto& r) { r.template read<toy::at>(); }
    static int steps(const toy::instance&, int, std::span<const int> v) { return v[0] == 1 ? 2 : v[0] == 2 ? 1 : 0; }
};
struct cell_while_lamp_on { // lamp 0 on: the robot's cell; off: 3 (its cell does not matter)
    static void reads(auto& r) {
        const int lit = r.template read<toy::on>(0);
        r.template read_when<toy::at>(lit);
    }
    static int steps(const toy::instance&, int, std::span<const int> v) { return v[0] ? v[1] : 3; }
};
struct weighted : toy::domain {
    using goal_bound = sum_of<lamp_off, weight_of_cell, cell_while_lamp_on>;
};

/// An admissible toy bound: each lamp that is off needs a toggle, one per step (a toggle
/// needs the robot on its cell). A named type derived from sum_of is a sum as well.
struct lamps_left : sum_of<lamp_off> {};
struct lamps_off : toy::domain {
    using goal_bound = lamps_left;
};
static_assert(has_goal_terms<lamps_off> && has_goal_terms<weighted> && !has_goal_terms<toy::domain>);

TEST_CASE("model/goal_terms: each ground term's table holds its steps on every input") {
    const toy::instance in{.cells = 3};
    const auto g = model::lower<weighted>(in);
    REQUIRE(g.goal_terms.size() == 5); // a lamp_off per cell, then the two whole-state terms
    const auto tables = model::tabulate_goal_terms<weighted>(in, g, {false, false});
    REQUIRE(tables.size() == 5);
    for (int c = 0; c < 3; ++c) {
        CHECK(g.goal_terms[c].object == c);
        CHECK(tables[c].values == std::vector<int>{1, 0});
        CHECK(tables[c].max == 1);
    }
    CHECK(tables[3].values == std::vector<int>{0, 2, 1});
    CHECK(tables[3].max == 2);
    // lamp 0 off: 3 whatever the cell (every key of the row holds it); on: the cell.
    CHECK(tables[4].values == std::vector<int>{3, 3, 3, 0, 1, 2});
    CHECK(tables[4].max == 3);
}

TEST_CASE("encode/goal_terms: on every state the sum's variables have one value, the sum's") {
    const toy::instance in{.cells = 3};
    const auto g = model::lower<weighted>(in);
    const encode::goal_term_clauses terms(g, model::tabulate_goal_terms<weighted>(in, g, {false, false}));
    CHECK(terms.max_sum() == 3 + 2 + 3);
    sat::solver<> s;
    std::vector<sat::var> atom(static_cast<std::size_t>(g.num_atoms));
    for (auto& v : atom) v = s.new_var();
    for (const auto& grp : g.groups) { // a functional fluent has one value
        std::vector<sat::lit> x;
        for (int k = 0; k < grp.size; ++k) x.push_back(sat::lit::positive(atom[grp.first + k]));
        const sat::lit some = encode::some_of(s, x, true);
        s.add_clause(std::vector<sat::lit>{some});
    }
    const auto sum = terms.define(s, [&](model::literal l) { return sat::lit::make(atom[l.index], l.negated); });
    REQUIRE(sum.size() == static_cast<std::size_t>(terms.max_sum()));
    std::set<std::vector<bool>> states;
    s.enumerate({}, 0, [&](const sat::solver<>& m) {
        auto holds = [&](sat::var v) { return m.model_value(v) == sat::lbool::true_; };
        std::vector<bool> state;
        for (auto v : atom) state.push_back(holds(v));
        CHECK(states.insert(state).second); // each state once: the new variables are functions of it
        int on[3], at = -1;
        for (int c = 0; c < 3; ++c) on[c] = holds(atom[g.goal_terms[c].inputs[0].first]) ? 1 : 0;
        const auto& at_input = g.goal_terms[3].inputs[0];
        for (int c = 0; c < at_input.size; ++c)
            if (holds(atom[at_input.first + c])) at = c;
        const int expected = (1 - on[0]) + (1 - on[1]) + (1 - on[2]) +
                             (at == 1   ? 2
                              : at == 2 ? 1
                                        : 0) +
                             (on[0] ? at : 3);
        for (int j = 1; j <= terms.max_sum(); ++j) {
            CAPTURE(on[0], on[1], on[2], at, j);
            CHECK(holds(sum[j - 1].variable()) == (expected >= j)); // o_j is a positive literal
        }
        return true;
    });
    CHECK(states.size() == 8 * 3); // every state of three lamps and three cells
}

template <class P> std::set<std::string> plans_of(const toy::instance& in, bool bound) {
    const P planner(in);
    solve_options opt{.mode = mode::all, .domain_bound = bound};
    std::set<std::string> out;
    for (const auto& p : planner.solve(opt).plans) out.insert(canonical(planner.problem(), p));
    return out;
}

TEST_CASE("encode/goal_terms: the toy bound keeps every plan, whatever the strategy") {
    for (int horizon : {3, 4, 5}) {
        const toy::instance in{.cells = 3, .horizon = horizon, .max_on = 3};
        CAPTURE(horizon);
        using D = lamps_off;
        auto same = [&]<class P>(P*) {
            const auto with = plans_of<P>(in, true), without = plans_of<P>(in, false);
            CHECK(with == without);
            return with.size();
        };
        const auto n = same(static_cast<planner<D>*>(nullptr));
        CHECK(n > 0);
        CHECK(same(static_cast<planner<D, Pre<toy::power>>*>(nullptr)) == n);
        CHECK(same(static_cast<planner<D, Interleaved<toy::power>>*>(nullptr)) == n);
        CHECK(same(static_cast<planner<D, Filter<toy::power>>*>(nullptr)) == n);
        CHECK(same(static_cast<planner<D, Replan<toy::power>>*>(nullptr)) == n);
    }
}

TEST_CASE("encode/goal_terms: legged plans are the same with its bound's clauses as without") {
    // Filter and Replan enumerate candidates: the tiny instances only.
    std::vector<std::pair<std::string, std::vector<const char*>>> runs;
    for (const auto& file : test_support::instance_files(test_support::reference_file("tiny"), "legged"))
        runs.push_back({file, {"all=int", "leg=pre,bal=int", "all=filt", "all=repl", "all=none"}});
    for (const auto* name : {"legged/ll-01.json", "legged/ll-02.json", "legged/ll-03.json"})
        runs.push_back({test_support::instance_file(name), {"all=int", "leg=pre,bal=int"}});
    for (const auto& [file, specs] : runs) {
        const auto in = legged::load_instance(file);
        for (const char* spec : specs) {
            CAPTURE(file, spec);
            const auto with = test_support::run_spec<legged::domain>(in, spec, {.mode = mode::all});
            const auto without =
                test_support::run_spec<legged::domain>(in, spec, {.mode = mode::all, .domain_bound = false});
            CHECK(with.plan_set() == without.plan_set());
            if (std::string(spec) != "all=none") CHECK(with.invalid.empty()); // none: unchecked candidates
            if (std::string(spec) == "all=filt") // the same candidates: the bound holds for every one
                CHECK(with.stats.infeasible_all == without.stats.infeasible_all);
        }
    }
}

/// A term that reads every lamp: its space grows as 2^cells.
struct all_lamps {
    static void reads(auto& r) {
        for (int c = 0; c < r.template count<toy::cell>(); ++c) r.template read<toy::on>(c);
    }
    static int steps(const toy::instance& in, int, std::span<const int> v) {
        if (in.throw_at >= 0 && v[0]) throw std::runtime_error("meter broken");
        return in.max_on - v[0]; // negative when max_on is 0 and lamp 0 is on
    }
};
struct wide : toy::domain {
    using goal_bound = sum_of<all_lamps>;
};

TEST_CASE("model/goal_terms: a term too wide, one that throws, one below zero: errors that say so") {
    {
        const toy::instance in{.cells = 21};
        const auto g = model::lower<wide>(in);
        REQUIRE_THROWS_WITH(model::tabulate_goal_terms<wide>(in, g, {false, false}),
                            Catch::Contains("term 0 of the goal bound") && Catch::Contains("more than 1048576 inputs"));
        const planner<wide> p(in);
        CHECK_THROWS_AS(p.solve({}), usage_error);
    }
    {
        const toy::instance in{.cells = 3, .throw_at = 1};
        const auto g = model::lower<wide>(in);
        REQUIRE_THROWS_WITH(model::tabulate_goal_terms<wide>(in, g, {false, false}),
                            Catch::Contains("term 0 of the goal bound threw") && Catch::Contains("meter broken"));
        const planner<wide> p(in);
        CHECK_THROWS_AS(p.solve({}), check_error);
    }
    {
        const toy::instance in{.cells = 3, .max_on = 0};
        const auto g = model::lower<wide>(in);
        REQUIRE_THROWS_WITH(model::tabulate_goal_terms<wide>(in, g, {false, false}),
                            Catch::Contains("term 0 of the goal bound returned -1"));
    }
}

} // namespace goal_terms_test
