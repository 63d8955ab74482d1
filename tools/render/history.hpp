#pragma once
// From a plan to what the drawers need: the states S_0..S_n (executed by the
// simulator on the ground problem), the values of a domain's fluents in one
// state (read through the domain's atom layout), and each step's caption.
#include <string>
#include <vector>

#include <hybrid/error.hpp>
#include <hybrid/model/context.hpp>
#include <hybrid/model/plan.hpp>
#include <hybrid/model/simulate.hpp>

namespace hybrid::render {

/// S_0..S_n of `p`; a plan that the simulator refuses is a usage_error naming why.
inline std::vector<model::state> history_of(const model::ground_problem& g, const plan& p) {
    std::vector<model::state> states;
    if (auto why = model::simulator(g).run(p, states)) throw usage_error("render: not a plan of this problem: " + *why);
    return states;
}

/// Reads one state through a domain's layout: `holds<F>(args...)` for a boolean
/// fluent, `value<F>(args...)` for the value index of a functional one.
template <class D> class state_reader {
public:
    state_reader(const model::layout<D>& l, const model::state& s) : layout_(&l), state_(&s) {}

    template <class F, class... Args> bool holds(Args... args) const {
        return (*state_)[layout_->template row_atom<F>(args...)];
    }
    template <class F, class... Args> int value(Args... args) const {
        const auto first = layout_->template row_atom<F>(args...);
        for (int v = 0; v < layout_->template shape<F>().values; ++v)
            if ((*state_)[first + v]) return v;
        throw usage_error("render: fluent " + std::string(F::name) + " has no value in a state");
    }

private:
    const model::layout<D>* layout_;
    const model::state* state_;
};

/// "state k of n — after a(…) b(…)" (the step's actions sorted as in the
/// canonical form), or "state 0 of n — initial state".
inline std::string step_caption(const model::ground_problem& g, const plan& p, std::size_t k) {
    const std::string head = "state " + std::to_string(k) + " of " + std::to_string(p.steps.size()) + " — ";
    if (k == 0) return head + "initial state";
    return head + "after " + canonical(g, plan{{p.steps[k - 1]}});
}

} // namespace hybrid::render
