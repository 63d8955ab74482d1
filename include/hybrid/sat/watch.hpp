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
#include <cstdint>

#include "clause_arena.hpp"

namespace hybrid::sat {

inline constexpr std::uint32_t reason_none = 0xffffffffu;
inline constexpr std::uint32_t reason_binary_flag = 0x80000000u;
constexpr bool is_binary_reason(std::uint32_t r) { return r != reason_none && (r & reason_binary_flag); }
constexpr std::uint32_t binary_reason(lit other) { return reason_binary_flag | other.code; }
constexpr lit binary_reason_literal(std::uint32_t r) { return lit{r & ~reason_binary_flag}; }

struct watcher {
    static constexpr clause_ref binary = 0xffffffffu; // marks a binary clause
    std::uint32_t blocker;  // code of another literal of the clause (the other one, if binary)
    clause_ref clause;      // arena reference, or binary
    bool is_binary() const { return clause == binary; }
};

} // namespace hybrid::sat
