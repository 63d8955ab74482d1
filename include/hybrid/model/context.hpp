#pragma once
// The contexts through which a domain states its rules. Each turns typed
// references (`is<leg_at>(l, c)`, `does<lift>(l)`) into plain literals of the
// ground problem; a fluent or action the domain does not list, or a wrong
// number of arguments, is a compile error naming the rule.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "../error.hpp"
#include "domain.hpp"
#include "ground.hpp"
#include "objects.hpp"
#include "../detail/gcc_false_positives.hpp"

HYBRID_GCC_FALSE_POSITIVES_OFF

namespace hybrid::model {

/// Where the atoms of a fluent (or the actions of an action type) sit in the flat range.
struct table_shape {
    std::int32_t offset = 0;
    std::vector<int> sizes; ///< one per parameter
    int values = 1;         ///< value count of a functional fluent, else 1
    std::int32_t rows() const {
        std::int32_t n = 1;
        for (int s : sizes) n *= s;
        return n;
    }
    std::int32_t count() const { return rows() * values; }
};

namespace detail {
template <class I, class... Sets> std::vector<int> sizes_of(const I& in, list<Sets...>*) {
    return {object_count<Sets>(in)...};
}
template <class Params> constexpr std::size_t arity = size_v<Params>;

inline std::int32_t flatten(const table_shape& s, std::initializer_list<int> args, std::string_view what) {
    std::int32_t row = 0;
    std::size_t k = 0;
    for (int a : args) {
        if (a < 0 || a >= s.sizes[k])
            throw usage_error(std::string(what) + ": argument " + std::to_string(k) + " = " + std::to_string(a) +
                              " is outside its object set (size " + std::to_string(s.sizes[k]) + ")");
        row = row * s.sizes[k] + a;
        ++k;
    }
    return row;
}
} // namespace detail

/// The flat layout of a domain's atoms and actions on one instance.
template <class D> struct layout {
    using instance = typename D::instance;
    using fluents = typename D::fluents;
    using actions = typename D::actions;

    const instance* in = nullptr;
    std::array<table_shape, size_v<fluents>> fluent_shapes;
    std::array<table_shape, size_v<actions>> action_shapes;
    std::int32_t num_atoms = 0, num_actions = 0;

    explicit layout(const instance& i) : in(&i) {
        std::size_t k = 0;
        for_each_type<fluents>([&]<class F>(F*) {
            auto& s = fluent_shapes[k++];
            s.offset = num_atoms;
            s.sizes = detail::sizes_of(i, static_cast<typename F::params*>(nullptr));
            if constexpr (is_functional_v<F>) s.values = object_count<typename F::value_set>(i);
            num_atoms += s.count();
        });
        k = 0;
        for_each_type<actions>([&]<class A>(A*) {
            auto& s = action_shapes[k++];
            s.offset = num_actions;
            s.sizes = detail::sizes_of(i, static_cast<typename A::params*>(nullptr));
            num_actions += s.count();
        });
    }

    template <class F> const table_shape& shape() const { return fluent_shapes[index_of_v<F, fluents>]; }
    template <class F> static std::string fluent_name() {
        if constexpr (requires { F::name; })
            return "fluent " + std::string(F::name);
        else
            return "fluent #" + std::to_string(index_of_v<F, fluents>);
    }

    /// Atom of boolean fluent F(args), or first atom of the value group of functional F(args).
    template <class F, class... Args> std::int32_t row_atom(Args... args) const {
        const auto& s = shape<F>();
        return s.offset + detail::flatten(s, {static_cast<int>(args)...}, fluent_name<F>()) * s.values;
    }
    template <class A, class... Args> std::int32_t action_index(Args... args) const {
        const auto& s = action_shapes[index_of_v<A, actions>];
        return s.offset + detail::flatten(s, {static_cast<int>(args)...}, A::name);
    }
};

#define HYBRID_REQUIRE_FLUENT(F)                                                                                       \
    static_assert(contains_v<F, typename D::fluents>,                                                                  \
                  "hybrid: this fluent is not one of the domain's fluents (add it to Domain::fluents)")
#define HYBRID_REQUIRE_ACTION(A)                                                                                       \
    static_assert(contains_v<A, typename D::actions>,                                                                  \
                  "hybrid: this action is not one of the domain's actions (add it to Domain::actions)")

/// Reading state atoms: `is<F>(args...)` (boolean) or `is<F>(args..., value)` (functional).
template <class D> class state_view {
public:
    using instance_type = typename D::instance;
    explicit state_view(const layout<D>& l, ground_problem& g) : layout_(&l), ground_(&g) {}

    const instance_type& instance() const { return *layout_->in; }
    template <class Set> int count() const { return object_count<Set>(instance()); }

    template <class F, class... Args> literal is(Args... args) const {
        HYBRID_REQUIRE_FLUENT(F);
        constexpr std::size_t arity = detail::arity<typename F::params>;
        if constexpr (is_functional_v<F>) {
            static_assert(
                sizeof...(Args) == arity + 1,
                "hybrid: is<F>(args..., value) on a functional fluent takes its arguments and then one value");
            return pick<F>(std::array<int, sizeof...(Args)>{static_cast<int>(args)...});
        } else {
            static_assert(sizeof...(Args) == arity,
                          "hybrid: is<F>(args...) on a boolean fluent takes exactly its arguments");
            return {layout_->template row_atom<F>(args...), false};
        }
    }

protected:
    template <class F, std::size_t N> literal pick(const std::array<int, N>& a) const {
        return [&]<std::size_t... I>(std::index_sequence<I...>) {
            const auto& s = layout_->template shape<F>();
            int v = a[N - 1];
            if (v < 0 || v >= s.values)
                throw usage_error(layout<D>::template fluent_name<F>() + ": value " + std::to_string(v) +
                                  " is outside its value set (size " + std::to_string(s.values) + ")");
            return literal{layout_->template row_atom<F>(a[I]...) + v, false};
        }
        (std::make_index_sequence<N - 1>{});
    }

    const layout<D>* layout_;
    ground_problem* ground_;
};

/// Clauses over every state, into the ground problem's list `Clauses`.
template <class D, std::vector<std::vector<literal>> ground_problem::*Clauses>
class state_clause_context : public state_view<D> {
public:
    using state_view<D>::state_view;
    void clause(std::vector<literal> lits) { (this->ground_->*Clauses).push_back(std::move(lits)); }
    void never(std::initializer_list<literal> conj) {
        std::vector<literal> c;
        for (literal l : conj) c.push_back(!l);
        clause(std::move(c));
    }
};

/// Rules on every state: invariants.
template <class D> class invariant_context : public state_clause_context<D, &ground_problem::invariants> {
public:
    using state_clause_context<D, &ground_problem::invariants>::state_clause_context;
    void at_most_one(std::vector<literal> lits) { this->ground_->state_at_most_one.push_back(std::move(lits)); }
};

/// Lemmas on every state: clauses the actions keep true from S0 on, so that stating
/// them changes no plan (ground_problem::implied).
template <class D> using implied_context = state_clause_context<D, &ground_problem::implied>;

/// Rules on one step: state at t and actions at t. What they do not forbid is a
/// step, the empty set of actions too (a no-op step) unless at_least_one asks for one.
template <class D> class step_context : public state_view<D> {
public:
    using state_view<D>::state_view;

    template <class A, class... Args> literal does(Args... args) const {
        HYBRID_REQUIRE_ACTION(A);
        static_assert(sizeof...(Args) == detail::arity<typename A::params>,
                      "hybrid: does<A>(args...) takes exactly the action's arguments");
        return this->ground_->action(this->layout_->template action_index<A>(args...));
    }

    /// The enabled actions of type A, optionally those whose arguments satisfy pred.
    template <class A> std::vector<std::int32_t> all() const {
        return all<A>([](auto...) { return true; });
    }
    template <class A, class Pred> std::vector<std::int32_t> all(Pred pred) const {
        HYBRID_REQUIRE_ACTION(A);
        std::vector<std::int32_t> out;
        const auto& s = this->layout_->action_shapes[index_of_v<A, typename D::actions>];
        std::vector<int> args(s.sizes.size(), 0);
        for (std::int32_t r = 0; r < s.rows(); ++r) {
            std::int32_t rest = r;
            for (std::size_t k = s.sizes.size(); k-- > 0;) {
                args[k] = rest % s.sizes[k];
                rest /= s.sizes[k];
            }
            if (this->ground_->enabled[s.offset + r] &&
                call_with(pred, args, std::make_index_sequence<detail::arity<typename A::params>>{}))
                out.push_back(s.offset + r);
        }
        return out;
    }
    std::vector<std::int32_t> all_actions() const {
        std::vector<std::int32_t> out;
        for (std::int32_t a = 0; a < this->ground_->num_actions; ++a)
            if (this->ground_->enabled[a]) out.push_back(a);
        return out;
    }

    void at_most_one(const std::vector<std::int32_t>& g) { group(g).at_most_one = true; }
    void at_least_one(const std::vector<std::int32_t>& g) { group(g).at_least_one = true; }
    /// No action of `a` in a step with an action of `b`.
    void exclusive(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
        auto ia = group_id(a), ib = group_id(b);
        this->ground_->exclusive_groups.emplace_back(ia, ib);
    }
    /// A clause over the step's state and actions.
    void clause(std::vector<literal> lits) { this->ground_->step_clauses.push_back(std::move(lits)); }
    void never(std::initializer_list<literal> conj) {
        std::vector<literal> c;
        for (literal l : conj) c.push_back(!l);
        clause(std::move(c));
    }

private:
    template <class Pred, std::size_t... I>
    static bool call_with(Pred& p, const std::vector<int>& a, std::index_sequence<I...>) {
        return p(a[I]...);
    }

    std::int32_t group_id(const std::vector<std::int32_t>& g) {
        auto& ids = (*group_ids_)[g];
        if (ids == 0) {
            this->ground_->action_groups.push_back({g, false, false});
            ids = static_cast<std::int32_t>(this->ground_->action_groups.size());
        }
        return ids - 1;
    }
    action_group& group(const std::vector<std::int32_t>& g) { return this->ground_->action_groups[group_id(g)]; }

public:
    std::map<std::vector<std::int32_t>, std::int32_t>* group_ids_ = nullptr;
};

/// The rules of one ground action: preconditions (state at t, other actions at t)
/// and effects (state at t+1), each implicitly conditioned on the action.
template <class D> class action_context : public step_context<D> {
public:
    action_context(const layout<D>& l, ground_problem& g, std::int32_t self) : step_context<D>(l, g), self_(self) {}

    literal self() const { return this->ground_->action(self_); }
    void require(literal l) { require_any({l}); }
    void require_any(std::initializer_list<literal> any) { require_any(std::vector<literal>(any)); }
    void require_any(std::vector<literal> any) {
        any.insert(any.begin(), !self());
        this->ground_->step_clauses.push_back(std::move(any));
    }
    /// conditions → l, while this action happens.
    void require_when(std::initializer_list<literal> conditions, literal l) {
        std::vector<literal> c{!self()};
        for (literal x : conditions) c.push_back(!x);
        c.push_back(l);
        this->ground_->step_clauses.push_back(std::move(c));
    }
    /// Effect on S_{t+1}: a state literal (positive for a value of a functional fluent).
    void set(literal target) { set_when({}, target); }
    void set_when(std::initializer_list<literal> conditions, literal target) {
        if (this->ground_->is_action(target)) throw usage_error("an effect must be a state literal, not an action");
        for (literal c : conditions)
            if (this->ground_->is_action(c)) throw usage_error("an effect condition must be a state literal");
        this->ground_->effects.push_back({self_, std::vector<literal>(conditions), target});
    }

private:
    std::int32_t self_;
};

/// S0: `set(literal)` makes an atom true; every other atom is false.
template <class D> class initial_context : public state_view<D> {
public:
    using state_view<D>::state_view;
    void set(literal l) {
        if (l.negated) return; // false is the default
        this->ground_->initial[l.index] = true;
    }
};

/// S_n: clauses that the final state satisfies.
template <class D> class goal_context : public state_view<D> {
public:
    using state_view<D>::state_view;
    void require(literal l) { this->ground_->goal.push_back({l}); }
    void require_any(std::vector<literal> any) { this->ground_->goal.push_back(std::move(any)); }
};

/// What a check reads: `read<F>(args...)` appends one input.
template <class D> class reads_context {
public:
    reads_context(const layout<D>& l, ground_check& out) : layout_(&l), out_(&out) {}
    const typename D::instance& instance() const { return *layout_->in; }
    template <class Set> int count() const { return object_count<Set>(instance()); }

    /// Appends the input F(args...) and returns its index among the check's inputs.
    template <class F, class... Args> int read(Args... args) {
        HYBRID_REQUIRE_FLUENT(F);
        static_assert(
            sizeof...(Args) == detail::arity<typename F::params>,
            "hybrid: read<F>(args...) takes exactly the fluent's arguments (a functional fluent is read whole)");
        const auto& s = layout_->template shape<F>();
        out_->inputs.push_back({layout_->template row_atom<F>(args...), is_functional_v<F> ? s.values : 0, -1});
        return static_cast<int>(out_->inputs.size()) - 1;
    }

    /// Like read, for an input that matters only when boolean input `condition`
    /// (an index read returned) is 1: the check must then ignore its value.
    template <class F, class... Args> int read_when(int condition, Args... args) {
        if (condition < 0 || condition >= static_cast<int>(out_->inputs.size()) || out_->inputs[condition].size != 0)
            throw usage_error("read_when: the condition must be an earlier boolean input of the same check");
        int i = read<F>(args...);
        out_->inputs[i].relevant_if = condition;
        return i;
    }

    /// The check applies only where boolean fluent F(args...) has value `holds`.
    template <class F, class... Args> void guard(bool holds, Args... args) {
        HYBRID_REQUIRE_FLUENT(F);
        static_assert(!is_functional_v<F>, "hybrid: guard<F> takes a boolean fluent");
        static_assert(sizeof...(Args) == detail::arity<typename F::params>,
                      "hybrid: guard<F>(holds, args...) takes exactly the fluent's arguments");
        out_->guards.push_back({layout_->template row_atom<F>(args...), !holds});
    }

private:
    const layout<D>* layout_;
    ground_check* out_;
};

#undef HYBRID_REQUIRE_FLUENT
#undef HYBRID_REQUIRE_ACTION

} // namespace hybrid::model

HYBRID_GCC_FALSE_POSITIVES_ON
