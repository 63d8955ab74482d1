#pragma once
// How the hot loop refers to clauses: watchers and reasons.
//
// A watcher sits in the list of the literal it watches and holds a blocker, another
// literal of the clause: when the blocker is true the clause is satisfied and is skipped
// without touching the arena (Chu, Harwood & Stuckey 2009; MiniSat 2.2). A binary clause
// is stored only as two watchers whose blocker is the other literal (CaDiCaL, Glucose):
// propagating it never reads memory beyond the watch list.
//
// A reason (and a conflict) is one 32-bit word: reason_none for decisions and level-0
// units, reason_binary_flag | code of the other literal for a binary clause, or the
// clause_ref of an arena clause, whose literal 0 is then the implied literal.
#include <cassert>
#include <cstdint>

#include "clause_arena.hpp"

namespace hybrid::sat {

inline constexpr std::uint32_t reason_none = 0xffffffffu;
inline constexpr std::uint32_t reason_binary_flag = 0x80000000u;
// The encoding is unambiguous only while clause references stay below the flag bit (the
// arena's size limit) and literal codes below reason_binary_flag - 1, so that no binary
// reason equals reason_none: at most max_vars variables (asserted by new_var).
static_assert(clause_arena::max_words <= reason_binary_flag, "a clause_ref reason must not look like a binary one");
inline constexpr var max_vars = (var{1} << 30) - 1;
static_assert(lit::negative(max_vars - 1).code < reason_binary_flag - 1,
              "the last literal code must stay below reason_none");
constexpr bool is_binary_reason(std::uint32_t r) { return r != reason_none && (r & reason_binary_flag); }
constexpr std::uint32_t binary_reason(lit other) {
    assert(other.code < reason_binary_flag - 1);
    return reason_binary_flag | other.code;
}
constexpr lit binary_reason_literal(std::uint32_t r) { return lit{r & ~reason_binary_flag}; }

struct watcher {
    static constexpr clause_ref binary = 0xffffffffu; // marks a binary clause
    static_assert(binary >= clause_arena::max_words, "no arena clause has the binary marker as its reference");
    std::uint32_t blocker; // code of another literal of the clause (the other one, if binary)
    clause_ref clause;     // arena reference, or binary
    bool is_binary() const { return clause == binary; }
};

} // namespace hybrid::sat
