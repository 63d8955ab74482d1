#pragma once
// The nogood of an explained failure (model/check_explanation.hpp), over one
// state: the negated guards (the check applies only where they hold), then per
// input "its value is not one that the explanation allows". An input that
// allows every value adds nothing, one that allows a single value adds that
// value's negated literal (today's nogood, when nothing is widened), and a
// value group that allows several values adds its other values' atoms.
#include <vector>

#include "../model/check_explanation.hpp"
#include "../model/ground.hpp"
#include "pre.hpp"

namespace hybrid::strategy {

/// The clause over one state that forbids every input that e covers, given
/// the failing input `values` that e was built for. `is_false(l)` says whether
/// literal l is false where the clause is added: an input whose disjunction is
/// not all false there is kept as its value alone (a weaker but still falsified
/// clause), so that a nogood added as a conflict is one. Without `disjunctions`
/// every input the explanation does not drop enters as its value.
template <class IsFalse>
void explanation_clause(const model::ground_check& gc, const check_explanation& e, const std::vector<int>& values,
                        IsFalse&& is_false, std::vector<model::literal>& out, bool disjunctions = true) {
    out.clear();
    for (auto g : gc.guards) out.push_back(!g);
    for (std::size_t i = 0; i < gc.inputs.size(); ++i) {
        const auto& x = gc.inputs[i];
        const int n = e.count(i);
        if (n == x.domain()) continue;
        if (n > 1 && disjunctions) { // a value group: "one of the values outside the set"
            const std::size_t mark = out.size();
            bool falsified = true;
            for (int v = 0; v < x.size && falsified; ++v)
                if (!e.allowed(i, v)) {
                    out.push_back(detail::input_literal(x, v, true));
                    falsified = is_false(out.back());
                }
            if (falsified) continue;
            out.resize(mark);
        }
        out.push_back(detail::input_literal(x, values[i], false));
    }
}

} // namespace hybrid::strategy
