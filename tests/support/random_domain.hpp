#pragma once
// A domain whose whole content is data in its instance: random ground problems
// below the domain types. Boolean fluents flag(i) and one functional fluent
// level() = v; action act(k) has the preconditions (clauses over the state and
// the other actions of its step) and the conditional effects that instance.acts[k]
// lists; the step rules are random at-most-one / at-least-one groups and
// exclusions, or none; the two checks are random pass tables, one over the whole
// state, one per flag (with a guard and a read_when input). random_instance(seed)
// draws one, so that shapes no hand-written domain has are tested.
#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <vector>

#include <hybrid/plan.hpp>

namespace random_domain {

/// A state literal as data: code < atoms is flag(code), else level() = code - atoms.
struct lit {
    int code = 0;
    bool positive = true;
};

struct effect {
    std::vector<lit> conditions;
    lit target; ///< level() targets are positive (a functional fluent gets a new value)
};

struct action_data {
    std::vector<std::vector<lit>> preconditions; ///< clauses
    std::vector<int> not_with;                   ///< actions that never share its step
    std::vector<effect> effects;
};

struct instance {
    int atoms = 2, values = 2;
    std::vector<action_data> acts;
    std::vector<bool> initial_flags;
    int initial_level = 0;
    std::vector<lit> goal;
    bool step_rules = false;
    std::vector<std::vector<int>> at_most_one, at_least_one;
    std::vector<std::pair<int, int>> exclusive; ///< indices into at_most_one
    // check "table": reads `table_reads` (codes; flag(i) or the whole level()), passes where table_pass is 1
    std::vector<int> table_reads;
    std::vector<std::uint8_t> table_pass;
    // check "per" on flag o: guard flag(o) when per_guarded; reads flag((o+1) % atoms), then level() only when that
    // flag is on
    bool per_guarded = false;
    std::vector<std::vector<std::uint8_t>> per_pass; ///< per object, over (flag, level)
    int horizon = 2;
};

struct flag_set {
    static int count(const instance& in) { return in.atoms; }
};
struct value_set {
    static int count(const instance& in) { return in.values; }
};
struct action_set {
    static int count(const instance& in) { return static_cast<int>(in.acts.size()); }
};

struct flag : hybrid::boolean_fluent<hybrid::args<flag_set>> {
    static constexpr std::string_view name = "flag";
};
struct level : hybrid::functional_fluent<hybrid::args<>, value_set> {
    static constexpr std::string_view name = "level";
};

template <class Context> hybrid::model::literal literal_of(const Context& c, lit l) {
    const int atoms = c.instance().atoms;
    auto x = l.code < atoms ? c.template is<flag>(l.code) : c.template is<level>(l.code - atoms);
    return l.positive ? x : !x;
}

struct act : hybrid::action<hybrid::args<action_set>> {
    static constexpr std::string_view name = "act";
    static void define(auto& a, int k) {
        const action_data& d = a.instance().acts[k];
        for (const auto& clause : d.preconditions) {
            std::vector<hybrid::model::literal> any;
            for (lit l : clause) any.push_back(literal_of(a, l));
            if (any.size() == 2)
                a.require_when({!any[0]}, any[1]); // the same clause, through require_when
            else
                a.require_any(std::move(any));
        }
        for (int j : d.not_with) a.require(!a.template does<act>(j));
        for (const auto& e : d.effects) {
            if (e.conditions.empty())
                a.set(literal_of(a, e.target));
            else if (e.conditions.size() == 1)
                a.set_when({literal_of(a, e.conditions[0])}, literal_of(a, e.target));
            else
                a.set_when({literal_of(a, e.conditions[0]), literal_of(a, e.conditions[1])}, literal_of(a, e.target));
        }
    }
};

inline std::size_t table_index(std::span<const int> v, std::span<const int> sizes) {
    std::size_t i = 0;
    for (std::size_t k = 0; k < v.size(); ++k) i = i * sizes[k] + v[k];
    return i;
}

struct table_check {
    static constexpr std::string_view name = "table";
    static void reads(auto& r) {
        const auto& in = r.instance();
        for (int code : in.table_reads)
            if (code < in.atoms)
                r.template read<flag>(code);
            else
                r.template read<level>();
    }
    static bool feasible(const instance& in, int, std::span<const int> v) {
        std::vector<int> sizes;
        for (int code : in.table_reads) sizes.push_back(code < in.atoms ? 2 : in.values);
        return in.table_pass.at(table_index(v, sizes)) != 0;
    }
};

struct per_flag_check {
    static constexpr std::string_view name = "per";
    using per = flag_set;
    static void reads(auto& r, int o) {
        const auto& in = r.instance();
        if (in.per_guarded) r.template guard<flag>(true, o);
        int on = r.template read<flag>((o + 1) % in.atoms);
        r.template read_when<level>(on);
    }
    static bool feasible(const instance& in, int o, std::span<const int> v) {
        const int sizes[] = {2, in.values};
        return in.per_pass.at(o).at(table_index(v, sizes)) != 0;
    }
};

struct domain {
    using instance = random_domain::instance;
    using fluents = hybrid::list<flag, level>;
    using actions = hybrid::list<act>;
    using checks = hybrid::list<table_check, per_flag_check>;

    static void initial(auto& s) {
        const auto& in = s.instance();
        for (int i = 0; i < in.atoms; ++i)
            if (in.initial_flags[i]) s.set(s.template is<flag>(i));
        s.set(s.template is<level>(in.initial_level));
    }
    static void goal(auto& g) {
        for (lit l : g.instance().goal) g.require(literal_of(g, l));
    }
    static void step_rules(auto& s) {
        const auto& in = s.instance();
        if (!in.step_rules) return;
        auto members = [&](const std::vector<int>& ks) {
            return s.template all<act>([&](int k) { return std::find(ks.begin(), ks.end(), k) != ks.end(); });
        };
        for (const auto& g : in.at_most_one) s.at_most_one(members(g));
        for (const auto& g : in.at_least_one) s.at_least_one(members(g));
        for (auto [a, b] : in.exclusive) s.exclusive(members(in.at_most_one[a]), members(in.at_most_one[b]));
    }
};

/// A random instance; the same seed gives the same instance.
inline instance random_instance(std::uint32_t seed) {
    std::mt19937 rng(seed);
    auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    auto chance = [&](double p) { return std::bernoulli_distribution(p)(rng); };
    instance in;
    in.atoms = uniform(2, 3);
    in.values = uniform(2, 3);
    auto any_lit = [&] { return lit{uniform(0, in.atoms + in.values - 1), chance(0.6)}; };
    auto target = [&] {
        lit t{uniform(0, in.atoms + in.values - 1), chance(0.6)};
        if (t.code >= in.atoms) t.positive = true;
        return t;
    };
    in.acts.resize(uniform(3, 5));
    const int n = static_cast<int>(in.acts.size());
    for (int k = 0; k < n; ++k) {
        auto& d = in.acts[k];
        for (int c = uniform(0, 1) + chance(0.3); c > 0; --c) {
            d.preconditions.emplace_back();
            for (int m = uniform(1, 2); m > 0; --m) d.preconditions.back().push_back(any_lit());
        }
        if (chance(0.2)) d.not_with.push_back((k + uniform(1, n - 1)) % n);
        for (int e = uniform(1, 2); e > 0; --e) {
            effect eff{{}, target()};
            for (int c = uniform(0, 2); c > 0; --c) eff.conditions.push_back(any_lit());
            d.effects.push_back(eff);
        }
    }
    for (int i = 0; i < in.atoms; ++i) in.initial_flags.push_back(chance(0.3));
    in.initial_level = uniform(0, in.values - 1);
    for (int g = chance(0.7) ? 1 : 2; g > 0; --g) { // mostly what some effect makes true
        const auto& d = in.acts[uniform(0, n - 1)];
        in.goal.push_back(chance(0.7) ? d.effects[uniform(0, static_cast<int>(d.effects.size()) - 1)].target
                                      : any_lit());
    }
    in.step_rules = chance(0.6);
    if (in.step_rules) {
        auto subset = [&] {
            std::vector<int> s;
            for (int k = 0; k < n; ++k)
                if (chance(0.5)) s.push_back(k);
            if (s.empty()) s.push_back(uniform(0, n - 1));
            return s;
        };
        for (int g = uniform(0, 2); g > 0; --g) in.at_most_one.push_back(subset());
        if (chance(0.5)) in.at_least_one.push_back(subset());
        if (in.at_most_one.size() == 2 && chance(0.5)) in.exclusive.emplace_back(0, 1);
    }
    for (int r = uniform(1, 3); r > 0; --r) in.table_reads.push_back(uniform(0, in.atoms + in.values - 1));
    std::size_t space = 1;
    for (int code : in.table_reads) space *= code < in.atoms ? 2 : in.values;
    for (std::size_t i = 0; i < space; ++i) in.table_pass.push_back(chance(0.85));
    in.per_guarded = chance(0.5);
    in.per_pass.resize(in.atoms);
    for (auto& t : in.per_pass)
        for (int i = 0; i < 2 * in.values; ++i) t.push_back(chance(0.9));
    in.horizon = uniform(2, 4);
    return in;
}

} // namespace random_domain
