#pragma once
// A fifth strategy policy, written outside the library as a user would: the
// hybrid of Filter and Replan that the paper names as future work. It
// enumerates candidates like Filter, discarding the infeasible ones, and once
// it has refuted `Patience` of them it behaves like Replan: the failing inputs
// of each refuted candidate are forbidden in every state and the search starts
// afresh. Cheap refutations first; constraints only when refutations keep coming.
//
//     hybrid::planner<legged::domain, policies::FilterThenReplan<legged::balance, 16>>
#include <cstdint>
#include <string_view>

#include <hybrid/plan.hpp>

namespace policies {

template <class Check, std::uint64_t Patience = 8> struct FilterThenReplan {
    using check = Check; // the check it governs
    static constexpr std::string_view name = "filt-repl";

    /// The only hook: a verdict on each candidate (policies.hpp). The engine
    /// holds the policy as a member, so the count lives as long as one solve.
    template <class Ctx> hybrid::verdict on_candidate(Ctx& ctx) {
        if (refuted_ < Patience) {
            if (ctx.holds()) return hybrid::verdict::accept;
            ++refuted_;
            return hybrid::verdict::discard;
        }
        if (ctx.forbid_failures() == 0) return hybrid::verdict::accept;
        ++refuted_;
        return hybrid::verdict::restart;
    }

private:
    std::uint64_t refuted_ = 0;
};

} // namespace policies
