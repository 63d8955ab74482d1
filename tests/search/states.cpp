// search/states: the state-space search gives the SAT search's plans (the same
// canonical strings) under every strategy, the reference counts of the
// instance sets, BFS's counts on random toy instances, and the reachability
// bounds hold on every state of every plan. The slack instances' SAT plans are
// checked here only (against the state-space search's and so the references).
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>
#include <tuple>

#include <hybrid/model/explore.hpp>
#include <hybrid/model/lower.hpp>
#include <hybrid/model/reachability.hpp>
#include <hybrid/model/validate.hpp>
#include <hybrid/planner.hpp>
#include <hybrid/search/states/engine.hpp>
#include <hybrid/dispatch.hpp>
#include <hybrid/search/state_space.hpp>
#include <hybrid/strategy/spec.hpp>

#include "legged/domain.hpp"
#include "legged/planners.hpp"
#include "legged/load.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/planners.hpp"
#include "manipulation/load.hpp"
#include "support/planning.hpp"
#include "support/toy_planners.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace states_test {
using namespace hybrid;

namespace {

template <class D> strategy::strategy_table table(const std::string& spec) {
    return strategy::table_of(parse_strategy_spec(spec, check_names<D>()));
}

struct outcome {
    std::vector<std::string> plans;
    std::vector<std::string> invalid;
    statistics stats;
    std::set<std::string> set() const { return {plans.begin(), plans.end()}; }
};

/// A run's plans as canonical strings, each checked by the independent validator.
template <class D>
outcome outcome_of(const typename D::instance& in, const model::ground_problem& g, const std::string& spec,
                   const solve_result& r) {
    outcome out{{}, {}, r.stats};
    for (const auto& p : r.plans) {
        out.plans.push_back(canonical(g, p));
        if (auto why = model::validate<D>(in, g, p, spec != "all=none"))
            out.invalid.push_back(out.plans.back() + ": " + *why);
    }
    return out;
}

template <class D, class Engine>
outcome solve(const typename D::instance& in, const model::ground_problem& g, const std::string& spec,
              const solve_options& opt, int n) {
    Engine e(in, g, table<D>(spec), opt);
    return outcome_of<D>(in, g, spec, e.run(n));
}

/// The SAT search's planner for the spec (run-time dispatch), at makespan n.
template <class D>
outcome solve_sat(const typename D::instance& in, const model::ground_problem& g, const std::string& spec,
                  const solve_options& opt, int n) {
    solve_options o = opt;
    o.makespan = n;
    return outcome_of<D>(in, g, spec, make_planner<D>(in, parse_strategy_spec(spec, check_names<D>()))->solve(o));
}

/// The SAT search's outcomes on one instance at one makespan, once per mode and set of
/// checked checks: the specs that check the same checks have the same plans, whatever
/// their strategies (the SAT tests compare the strategies with each other), so the
/// first such spec stands for all.
template <class D> class sat_reference {
public:
    /// Requires: in and g (its lowering) outlive the reference.
    sat_reference(const typename D::instance& in, const model::ground_problem& g, int n) : in_(&in), g_(&g), n_(n) {}
    const outcome& get(const std::string& spec, mode m, std::uint64_t cap) {
        auto key = std::make_tuple(test_support::checked_checks(parse_strategy_spec(spec, check_names<D>())), m, cap);
        auto it = known_.find(key);
        if (it == known_.end())
            it = known_.emplace(key, solve_sat<D>(*in_, *g_, spec, {.mode = m, .max_plans = cap}, n_)).first;
        return it->second;
    }

private:
    const typename D::instance* in_;
    const model::ground_problem* g_;
    int n_;
    std::map<std::tuple<std::vector<bool>, mode, std::uint64_t>, outcome> known_;
};

/// Both searches on one instance (g its lowering): the same plans (all of them when
/// neither is capped).
template <class D>
void agree(const typename D::instance& in, const model::ground_problem& g, sat_reference<D>& sat_runs,
           const std::string& spec, mode m, int n, std::uint64_t cap = 10000) {
    solve_options opt{.mode = m, .max_plans = cap};
    const auto& sat = sat_runs.get(spec, m, cap);
    auto st = solve<D, search::states::state_engine<D>>(in, g, spec, opt, n);
    CAPTURE(spec, n, m == mode::all ? "all" : "first");
    CHECK(st.invalid.empty());
    CHECK_FALSE(st.stats.timed_out);
    CHECK_FALSE(st.stats.memory_out);
    CHECK(st.set().size() == st.plans.size());
    if (m == mode::first) {
        CHECK(st.plans.size() == sat.plans.size());
    } else if (sat.plans.size() < cap) {
        CHECK(st.set() == sat.set());
    } else {
        CHECK(st.plans.size() == cap);
    }
}

template <class D, class Load>
void reference_counts(Load load, const std::string& folder, const std::string& domain,
                      const std::vector<std::string>& specs, bool with_sat) {
    for (const auto& file : test_support::instance_files(folder, domain)) {
        const auto in = load(file);
        const auto ref = test_support::expected(file);
        const int n = ref.at("horizon").get<int>();
        const auto g = model::lower<D>(in);
        CAPTURE(file);
        auto r =
            solve<D, search::states::state_engine<D>>(in, g, "all=int", {.mode = mode::all, .max_plans = 10000}, n);
        CHECK(r.invalid.empty());
        if (ref.at("capped").get<bool>())
            CHECK(r.plans.size() == 10000);
        else {
            CHECK(r.plans.size() == ref.at("plans").get<std::uint64_t>());
            CHECK(r.stats.path_count == std::to_string(ref.at("plans").get<std::uint64_t>()));
        }
        if (ref.contains("candidates") && ref.at("candidates").is_number()) {
            auto c =
                solve<D, search::states::state_engine<D>>(in, g, "all=none", {.mode = mode::all, .max_plans = 1}, n);
            CHECK(c.stats.path_count == std::to_string(ref.at("candidates").get<std::uint64_t>()));
        }
        if (with_sat) {
            sat_reference<D> sat_runs(in, g, n);
            for (const auto& spec : specs) {
                agree<D>(in, g, sat_runs, spec, mode::all, n);
                agree<D>(in, g, sat_runs, spec, mode::first, n);
            }
        }
    }
}

const std::vector<std::string> legged_specs = {
    "all=none", "all=int", "leg=pre,bal=int", "all=filt", "all=repl", "leg=int,bal=repl-batch", "leg=filt,bal=int"};
const std::vector<std::string> manipulation_specs = {
    "all=none", "all=int", "all=pre", "all=filt", "all=repl", "rob=pre,pay=repl-inc", "rob=int,pay=filt"};

} // namespace

TEST_CASE("search/states: the tiny instances, every strategy, as the SAT search") {
    const auto tiny = test_support::reference_file("tiny");
    reference_counts<legged::domain>(legged::load_instance, tiny, "legged", legged_specs, true);
    reference_counts<manipulation::domain>(manipulation::load_instance, tiny, "manipulation", manipulation_specs, true);
}

TEST_CASE("search/states: the slack instances, Interleaved and Pre, as the SAT search") {
    reference_counts<legged::domain>(legged::load_instance, test_support::instance_file("legged/slack"), "legged",
                                     {"all=int", "leg=pre,bal=int"}, true);
    reference_counts<manipulation::domain>(manipulation::load_instance,
                                           test_support::instance_file("manipulation/slack"), "manipulation",
                                           {"all=int", "all=pre"}, true);
}

TEST_CASE("search/states: the public instances give the reference counts", "[.slow][slow]") {
    reference_counts<legged::domain>(legged::load_instance, test_support::instance_file("legged/"), "legged", {},
                                     false);
    reference_counts<manipulation::domain>(manipulation::load_instance, test_support::instance_file("manipulation/"),
                                           "manipulation", {}, false);
}

TEST_CASE("search/states: random toy instances give BFS's counts, with and without checks") {
    std::mt19937 rng(20261215);
    auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    for (int round = 0; round < 60; ++round) {
        toy::instance in;
        in.cells = pick(1, 4);
        in.start = pick(0, in.cells - 1);
        in.max_on = pick(0, in.cells);
        in.forbidden = pick(-1, in.cells - 1);
        const int n = pick(0, 6);
        const auto g = model::lower<toy::domain>(in);
        CAPTURE(in.cells, in.start, in.max_on, in.forbidden, n);
        auto passes = [&](const model::state& s) {
            std::vector<int> v;
            for (const auto& c : g.checks) {
                if (!model::applies(c, s)) continue;
                model::read_inputs(c, s, v);
                if (!model::evaluate_check<toy::domain>(in, c.kind, c.object, v)) return false;
            }
            return true;
        };
        const std::uint64_t candidates = model::count_plans(g, n), plans = model::count_plans(g, n, passes);
        for (std::string spec :
             {"all=none", "all=int", "all=pre", "all=filt", "all=repl", "power=int,glare=repl-batch"}) {
            CAPTURE(spec);
            auto r = solve<toy::domain, search::states::state_engine<toy::domain>>(
                in, g, spec, {.mode = mode::all, .max_plans = 100000}, n);
            CHECK(r.invalid.empty());
            CHECK(r.plans.size() == (spec == "all=none" ? candidates : plans));
            CHECK(r.set().size() == r.plans.size());
            if (spec == "all=none" || spec == "all=int" || spec == "all=pre")
                CHECK(r.stats.path_count == std::to_string(r.plans.size()));
            auto f =
                solve<toy::domain, search::states::state_engine<toy::domain>>(in, g, spec, {.mode = mode::first}, n);
            CHECK(f.plans.size() == ((spec == "all=none" ? candidates : plans) > 0 ? 1u : 0u));
            CHECK(f.invalid.empty());
        }
        // The smallest makespan, by layers, as the SAT search finds it.
        solve_options inc{.mode = mode::all, .incremental_max = n};
        auto a = solve_sat<toy::domain>(in, g, "all=int", inc, n);
        auto b = solve<toy::domain, search::states::state_engine<toy::domain>>(in, g, "all=int", inc, n);
        CHECK(a.set() == b.set());
        CHECK(a.stats.horizon == b.stats.horizon);
    }
}

TEST_CASE("search/states: every state of every plan is within the reachability bounds") {
    for (const auto& file : test_support::instance_files(test_support::reference_file("tiny"), "legged")) {
        const auto in = legged::load_instance(file);
        const auto g = model::lower<legged::domain>(in);
        const model::state_variables vars(g);
        const auto r = model::analyse_reachability(g);
        const int n = static_cast<int>(in.horizon);
        search::states::state_engine<legged::domain> e(in, g, table<legged::domain>("all=none"), {.mode = mode::all});
        auto result = e.run(n);
        REQUIRE(!result.plans.empty());
        for (const auto& p : result.plans) {
            std::vector<model::state> history;
            REQUIRE_FALSE(model::simulator(g).run(p, history));
            for (int t = 0; t <= n; ++t) {
                auto v = vars.values(history[t]);
                for (std::int32_t x = 0; x < vars.size(); ++x) {
                    CAPTURE(file, t, x, v[x]);
                    CHECK(r.may_hold(vars.fact(x, v[x]), t, n));
                }
            }
        }
    }
}

/// The domain's goal bound on each file under each spec: the same plans with it as
/// without, no more states, and at most the steps left on every state of every plan.
template <class D, class Load>
void goal_bound_is_admissible(Load load, const std::vector<std::string>& files, const std::vector<std::string>& specs) {
    for (const auto& file : files) {
        const auto in = load(file);
        const auto g = model::lower<D>(in);
        const model::state_variables vars(g);
        const int n = static_cast<int>(in.horizon);
        for (const auto& spec : specs) {
            CAPTURE(file, spec);
            solve_options opt{.mode = mode::all, .max_plans = 100000, .domain_bound = false};
            auto without = solve<D, search::states::state_engine<D>>(in, g, spec, opt, n);
            opt.domain_bound = true;
            auto with = solve<D, search::states::state_engine<D>>(in, g, spec, opt, n);
            CHECK(with.set() == without.set());
            CHECK(with.stats.states <= without.stats.states);
            search::states::domain_goal_bound<D> bound(in, g, vars, table<D>(spec).enforced());
            for (const auto& text : without.plans) {
                auto p = parse_plan(g, text);
                std::vector<model::state> history;
                REQUIRE_FALSE(model::simulator(g).run(p, history));
                for (int t = 0; t <= n; ++t) {
                    auto v = vars.values(history[t]);
                    CAPTURE(text, t);
                    CHECK(bound(v.data()) <= n - t);
                }
            }
        }
    }
}

TEST_CASE("search/states: the domains' goal bounds never exceed the steps left and keep every plan") {
    const auto tiny = test_support::reference_file("tiny");
    goal_bound_is_admissible<legged::domain>(legged::load_instance, test_support::instance_files(tiny, "legged"),
                                             {"all=none", "all=int", "all=filt", "leg=pre,bal=int"});
    std::vector<std::string> legged_files;
    for (const auto& name : {"legged/ll-01.json", "legged/ll-02.json", "legged/ll-03.json"})
        legged_files.push_back(test_support::instance_file(name));
    goal_bound_is_admissible<legged::domain>(legged::load_instance, legged_files, {"all=int", "leg=pre,bal=int"});
    auto manipulation_files = test_support::instance_files(tiny, "manipulation");
    goal_bound_is_admissible<manipulation::domain>(manipulation::load_instance, manipulation_files, {"all=none"});
    for (const auto& name : {"manipulation/rm-01.json", "manipulation/rm-02.json"})
        manipulation_files.push_back(test_support::instance_file(name));
    goal_bound_is_admissible<manipulation::domain>(manipulation::load_instance, manipulation_files, {"all=int"});
}

TEST_CASE("search/states: a layer limit stops the search with partial statistics") {
    const auto in = legged::load_instance(test_support::instance_file("legged/ll-02.json"));
    const auto g = model::lower<legged::domain>(in);
    search::states::state_engine<legged::domain> e(in, g, table<legged::domain>("all=none"), {.mode = mode::all},
                                                   {.max_layer_states = 100});
    auto r = e.run(static_cast<int>(in.horizon));
    CHECK(r.stats.memory_out);
    CHECK(r.stats.stop_reason.find("more than 100 states") != std::string::npos);
    CHECK(r.stats.plans == 0);
    CHECK(r.stats.time_all > 0);
    search::states::state_engine<legged::domain> m(in, g, table<legged::domain>("all=none"), {.mode = mode::all},
                                                   {.memory_mb = 1});
    auto rm = m.run(static_cast<int>(in.horizon));
    CHECK(rm.stats.memory_out);
    CHECK(rm.stats.stop_reason.find("MiB") != std::string::npos);
}

TEST_CASE("search/states: a planner with the state-space search template") {
    const auto in = legged::load_instance(test_support::instance_file("legged/ll-01.json"));
    using sat_planner = planner<legged::domain, Pre<legged::leg_reach>, Interleaved<legged::balance>>;
    using states_planner =
        planner<legged::domain, search::state_space, Pre<legged::leg_reach>, Interleaved<legged::balance>>;
    static_assert(std::is_same_v<states_planner::search_type, search::state_space>);
    const auto a = sat_planner(in).solve({.mode = mode::all});
    const states_planner p(in);
    const auto b = p.solve({.mode = mode::all});
    REQUIRE(a.plans.size() == b.plans.size());
    for (std::size_t i = 0; i < a.plans.size(); ++i) CHECK_FALSE(p.validate(b.plans[i]));
    CHECK(b.stats.checks[1].strategy == "int");
    CHECK(b.stats.states > 0);
}

} // namespace states_test
