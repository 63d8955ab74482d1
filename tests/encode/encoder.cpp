// encode/encoder.hpp: model counts projected on the action variables are plan
// counts (against the breadth-first count of model/explore.hpp and the
// reference counts), blocking clauses enumerate each plan once, the run is
// deterministic, the incremental horizon finds the smallest makespan, and the
// DIMACS export agrees with MiniSat.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <hybrid/model/explore.hpp>

#include "legged/domain.hpp"
#include "legged/planners.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/planners.hpp"
#include "manipulation/load.hpp"
#include "support/planning.hpp"
#include "support/toy_planners.hpp"
#include "tutorial/fetch.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace encoder_test {
using namespace hybrid;
using test_support::expected;
using test_support::instance_files;

namespace {

struct enumeration {
    std::uint64_t models = 0;         ///< count_models projected on the actions
    std::uint64_t total_models = 0;   ///< count_models on every variable (decision nogoods)
    std::vector<std::string> plans;   ///< by blocking clauses, in order
    std::vector<std::string> invalid; ///< plans the simulator rejects
};

/// Candidates with and without the reachability units (bounds: of the same ground problem),
/// with the product encoding from `product_from` literals on.
template <class D>
enumeration enumerate_candidates(const typename D::instance& in, int n,
                                 const encode::reachability_units* bounds = nullptr,
                                 std::size_t product_from = encode::product_threshold) {
    auto g = model::lower<D>(in);
    enumeration out;
    {
        sat::solver<> s;
        encode::encoder enc(g, bounds, product_from);
        enc.add_goal(s, n);
        std::vector<sat::var> actions;
        for (int t = 0; t < n; ++t)
            for (std::int32_t a = 0; a < g.num_actions; ++a) actions.push_back(enc.action_var(t, a));
        out.models = s.count_models(actions);
    }
    {
        sat::solver<> s;
        encode::encoder enc(g, bounds, product_from);
        enc.add_goal(s, n);
        out.total_models = s.count_models({});
    }
    sat::solver<> s;
    encode::encoder enc(g, bounds, product_from);
    enc.add_goal(s, n);
    while (s.solve() == sat::result::sat) {
        auto p = enc.extract([&](sat::var v) { return s.model_value(v) == sat::lbool::true_; }, n);
        out.plans.push_back(canonical(g, p));
        if (auto why = model::validate<D>(in, g, p, false)) out.invalid.push_back(out.plans.back() + ": " + *why);
        s.add_clause(enc.blocking_clause(p));
    }
    return out;
}

template <class D> void check_candidates(const typename D::instance& in, int n, std::uint64_t reference) {
    auto g = model::lower<D>(in);
    CHECK(model::count_plans(g, n) == reference);
    const encode::reachability_units units(g);
    std::vector<std::string> plans[2];
    // The paper's encoding (no units, ladders), then the units with the product encoding
    // on every at-most-one of four literals or more (the tiny instances have few values).
    for (int with_units = 0; with_units < 2; ++with_units) {
        CAPTURE(with_units);
        auto e = enumerate_candidates<D>(in, n, with_units ? &units : nullptr,
                                         with_units ? std::size_t{4} : encode::ladder_only);
        CHECK(e.models == reference);
        CHECK(e.total_models == reference); // a model is fixed by its actions
        CHECK(e.plans.size() == reference);
        CHECK(std::set<std::string>(e.plans.begin(), e.plans.end()).size() == e.plans.size());
        CHECK(e.invalid.empty());
        plans[with_units] = e.plans;
        std::sort(plans[with_units].begin(), plans[with_units].end());
    }
    CHECK(plans[0] == plans[1]); // implied clauses, another exact encoding: the same candidates
}

/// Every fact the units rule out on S_t is false in S_t of every plan of makespan n,
/// by the simulator's states (not the clauses); returns how many (fact, t) they rule out.
template <class D> std::size_t check_units_hold(const typename D::instance& in, int n) {
    auto g = model::lower<D>(in);
    const encode::reachability_units units(g);
    const auto e = enumerate_candidates<D>(in, n);
    const model::simulator sim(g);
    for (const auto& text : e.plans) {
        std::vector<model::state> history;
        REQUIRE_FALSE(sim.run(parse_plan(g, text), history));
        REQUIRE(static_cast<int>(history.size()) == n + 1);
        for (int t = 0; t <= n; ++t)
            for (const auto& k : units.facts()) {
                const bool holds = history[t][k.atom] == k.atom_value;
                if (holds && !units.may_hold(k, t, n)) FAIL(text << ": S_" << t << " has " << g.atom_names[k.atom]);
            }
    }
    std::size_t ruled_out = 0;
    for (int t = 0; t <= n; ++t)
        for (const auto& k : units.facts()) ruled_out += units.may_hold(k, t, n) ? 0 : 1;
    return ruled_out;
}

template <class D, class Load> void for_tiny(const std::string& domain, Load load) {
    for (const auto& f : instance_files(test_support::reference_file("tiny"), domain)) {
        CAPTURE(f);
        auto in = load(f);
        check_candidates<D>(in, in.horizon, expected(f).at("candidates").get<std::uint64_t>());
    }
}

} // namespace

TEST_CASE("encoder: candidates of the tiny legged instances") {
    for_tiny<legged::domain>("legged", legged::load_instance);
}
TEST_CASE("encoder: candidates of the tiny manipulation instances") {
    for_tiny<manipulation::domain>("manipulation", manipulation::load_instance);
}

TEST_CASE("encoder: candidates of the toy and tutorial domains, every makespan up to 5") {
    for (int n = 0; n <= 5; ++n) {
        CAPTURE(n);
        toy::instance in{.cells = 3};
        check_candidates<toy::domain>(in, n, model::count_plans(model::lower<toy::domain>(in), n));
        fetch::instance f;
        f.width = 3, f.height = 2;
        f.base = f.cell(0, 0), f.hand = f.cell(1, 0), f.cup = f.cell(1, 1), f.goal = f.cell(2, 1);
        check_candidates<fetch::domain>(f, n, model::count_plans(model::lower<fetch::domain>(f), n));
    }
}

TEST_CASE("encoder: the reachability units rule out only facts no plan has") {
    std::size_t ruled_out = 0;
    for (const auto& f : instance_files(test_support::reference_file("tiny"), "legged")) {
        CAPTURE(f);
        const auto in = legged::load_instance(f);
        ruled_out += check_units_hold<legged::domain>(in, in.horizon);
    }
    for (const auto& f : instance_files(test_support::reference_file("tiny"), "manipulation")) {
        CAPTURE(f);
        const auto in = manipulation::load_instance(f);
        ruled_out += check_units_hold<manipulation::domain>(in, in.horizon);
    }
    CHECK(ruled_out > 0); // they do fix something
}

TEST_CASE("encoder: ALL without checks stops at the cap on public instances") {
    for (const char* name : {"ll-01", "rm-02"}) {
        auto f =
            test_support::instance_file(std::string(name[0] == 'l' ? "legged/" : "manipulation/") + name + ".json");
        CAPTURE(f);
        auto ref = expected(f);
        auto exact = ref.contains("candidates_exact") ? ref["candidates_exact"] : ref["candidates"];
        REQUIRE(exact.get<std::uint64_t>() > 10000);
        auto run = [&](auto in) {
            using D = std::conditional_t<std::is_same_v<decltype(in), legged::instance>, legged::domain,
                                         manipulation::domain>;
            auto r = test_support::run_spec<D>(in, "all=none", {.mode = mode::all, .max_plans = 10000});
            CHECK(r.plans.size() == 10000);
            CHECK(r.stats.plans == 10000);
            CHECK(r.plan_set().size() == 10000);
            planner<D> p(in);
            std::size_t invalid = 0;
            for (const auto& plan : p.solve({.mode = mode::all, .max_plans = 200}).plans)
                invalid += p.validate(plan, false).has_value();
            CHECK(invalid == 0);
        };
        if (name[0] == 'l')
            run(legged::load_instance(f));
        else
            run(manipulation::load_instance(f));
    }
}

TEST_CASE("encoder: the same instance gives the same plans in the same order") {
    auto f = test_support::reference_file("tiny/tl-02.json");
    auto in = legged::load_instance(f);
    auto a = enumerate_candidates<legged::domain>(in, in.horizon),
         b = enumerate_candidates<legged::domain>(in, in.horizon);
    CHECK(a.plans == b.plans);
    auto m = manipulation::load_instance(test_support::instance_file("manipulation/rm-02.json"));
    auto x = test_support::run_spec<manipulation::domain>(m, "all=int", {.mode = mode::all});
    auto y = test_support::run_spec<manipulation::domain>(m, "all=int", {.mode = mode::all});
    CHECK(x.plans == y.plans);
    CHECK(x.plans.size() == 15);
}

namespace {
/// The smallest makespan with a feasible plan, trying makespans one by one.
template <class D> int smallest_by_steps(const typename D::instance& in, int max) {
    for (int n = 0; n <= max; ++n)
        if (test_support::run_spec<D>(in, "all=int", {.mode = mode::first, .makespan = n}).stats.plans > 0) return n;
    return -1;
}
template <class D> void check_incremental(const typename D::instance& in, int max, int reference) {
    auto r = test_support::run_spec<D>(in, "all=int", {.mode = mode::first, .incremental_max = max});
    CHECK(r.stats.horizon == reference);
    CHECK(r.plans.size() == (reference >= 0 ? 1u : 0u));
    CHECK(r.invalid.empty());
    for (const auto& p : r.plans) CHECK((p.empty() ? 0 : std::count(p.begin(), p.end(), ';') + 1) == reference);
}
} // namespace

TEST_CASE("encoder: the incremental horizon finds the smallest makespan") {
    for (const auto& f : instance_files(test_support::reference_file("tiny"), "legged")) {
        CAPTURE(f);
        auto in = legged::load_instance(f);
        check_incremental<legged::domain>(in, in.horizon + 1, smallest_by_steps<legged::domain>(in, in.horizon + 1));
    }
    for (const auto& f : instance_files(test_support::reference_file("tiny"), "manipulation")) {
        CAPTURE(f);
        auto in = manipulation::load_instance(f);
        check_incremental<manipulation::domain>(in, in.horizon + 1,
                                                smallest_by_steps<manipulation::domain>(in, in.horizon + 1));
    }
    for (const char* name : {"legged/ll-01", "legged/ll-02", "manipulation/rm-01", "manipulation/rm-02"}) {
        auto f = test_support::instance_file(std::string(name) + ".json");
        CAPTURE(f);
        int ref = expected(f).at("min_makespan").get<int>();
        if (name[0] == 'l')
            check_incremental<legged::domain>(legged::load_instance(f), ref + 2, ref);
        else
            check_incremental<manipulation::domain>(manipulation::load_instance(f), ref + 2, ref);
    }
    toy::instance toy{.cells = 3, .max_on = 3};
    check_incremental<toy::domain>(toy, 6, smallest_by_steps<toy::domain>(toy, 6));
}

namespace {
/// Parses a DIMACS CNF strictly; returns false when it is not well formed.
bool well_formed_cnf(const std::string& text, std::size_t& clauses) {
    std::istringstream in(text);
    std::string line;
    long vars = -1, declared = -1;
    clauses = 0;
    bool open = false;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == 'c') continue;
        std::istringstream ls(line);
        if (line[0] == 'p') {
            std::string p, cnf;
            if (vars >= 0 || !(ls >> p >> cnf >> vars >> declared) || cnf != "cnf") return false;
            continue;
        }
        if (vars < 0) return false;
        for (long l; ls >> l;) {
            if (l == 0) {
                ++clauses;
                open = false;
            } else if (std::labs(l) > vars) {
                return false;
            } else {
                open = true;
            }
        }
    }
    return !open && vars >= 0 && static_cast<std::size_t>(declared) == clauses;
}

/// MiniSat's answer on a CNF text: 10 sat, 20 unsat, -1 when MiniSat is not available.
int minisat(const std::string& cnf) {
    if (std::system("command -v minisat > /dev/null 2>&1") != 0) return -1;
    std::string path = std::string(HYBRID_BINARY_DIR) + "/encode_dimacs_check.cnf";
    std::ofstream(path) << cnf;
    int status = std::system(("minisat -verb=0 " + path + " > /dev/null 2>&1").c_str());
    std::remove(path.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

template <class D> void check_dimacs(const typename D::instance& in, const std::string& spec, int n) {
    auto choices = parse_strategy_spec(spec, check_names<D>());
    {
        const auto chosen = make_planner<D>(in, choices);
        const any_planner<D>& p = *chosen;
        std::ostringstream out;
        p.write_dimacs(out, {.makespan = n});
        std::size_t clauses = 0;
        REQUIRE(well_formed_cnf(out.str(), clauses));
        CHECK(clauses > 0);
        int ms = minisat(out.str());
        if (ms == -1) {
            WARN("minisat is not installed: DIMACS satisfiability not cross-checked");
            return;
        }
        bool ours = p.solve({.mode = mode::first, .makespan = n}).stats.plans > 0;
        CHECK(ms == (ours ? 10 : 20));
    }
}
} // namespace

TEST_CASE("encoder: write_dimacs gives a CNF whose satisfiability MiniSat confirms") {
    for (const auto& f : instance_files(test_support::reference_file("tiny"), "legged")) {
        CAPTURE(f);
        auto in = legged::load_instance(f);
        for (int n : {1, in.horizon}) {
            CAPTURE(n);
            check_dimacs<legged::domain>(in, "all=none", n);
            check_dimacs<legged::domain>(in, "leg=pre,bal=none", n);
        }
    }
    for (const auto& f : instance_files(test_support::reference_file("tiny"), "manipulation")) {
        CAPTURE(f);
        auto in = manipulation::load_instance(f);
        for (int n : {2, in.horizon}) {
            CAPTURE(n);
            check_dimacs<manipulation::domain>(in, "all=none", n);
            check_dimacs<manipulation::domain>(in, "all=pre", n);
        }
    }
}

} // namespace encoder_test
