#pragma once
// What a check or a domain's goal bound reads (model::check_input), taken from
// a state's variable values: a boolean input as 0 / 1, a functional fluent's
// input as its value.
#include <cstdint>
#include <string>
#include <vector>

#include "../../error.hpp"
#include "../../model/ground.hpp"
#include "../../model/state_variables.hpp"

namespace hybrid::search::states {

class input_reader {
public:
    /// `what` names the reader in the error for an input that is not one whole fluent.
    input_reader(const std::vector<model::check_input>& inputs, const model::state_variables& vars,
                 const std::string& what) {
        for (const auto& x : inputs) {
            if (x.size == 0) {
                readers_.push_back({vars.test({x.first, false}), false});
                continue;
            }
            const auto var = vars.var_of(x.first);
            if (vars.is_boolean(var) || vars.domain(var) != x.size || vars.atom_of(var, 0) != x.first)
                throw usage_error(what + " reads a value range that is not one functional fluent");
            readers_.push_back({{var, 0, true}, true});
        }
        for (const auto& r : readers_) vars_.push_back(r.test.var);
    }

    /// The inputs' values in the state v, into out (cleared first).
    void read(const std::int32_t* v, std::vector<int>& out) const {
        out.clear();
        for (const auto& r : readers_) out.push_back(r.range ? v[r.test.var] : (r.test.holds(v) ? 1 : 0));
    }
    /// The state variables read, one per input.
    const std::vector<std::int32_t>& vars() const { return vars_; }

private:
    struct reader {
        model::var_test test; ///< a boolean input: this test; a value range: its variable
        bool range;
    };
    std::vector<reader> readers_;
    std::vector<std::int32_t> vars_;
};

} // namespace hybrid::search::states
