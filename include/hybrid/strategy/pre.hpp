#pragma once
// Pre: every input of the check is evaluated before the search (or by the
// check's dedicated batch precomputation), and the failing ones are forbidden
// in every state. Compact form: for each value tuple of all inputs but one (the
// support input, the one with the largest domain), one support clause listing
// the support values that pass — or, when fewer fail than pass, one short
// clause per failing value.
#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "../error.hpp"
#include "../model/check.hpp"
#include "check_cache.hpp"

namespace hybrid::strategy {

/// The input table of ground check c: 1 where the check passes (first input slowest).
/// `check_limits` runs before the first input and then about every millisecond of
/// evaluation (before each input while one input takes longer), so that a time limit or
/// an interrupt stops a long precomputation within one call of a slow check (it throws
/// to stop it).
template <class D, class CheckLimits>
std::vector<std::uint8_t> precompute_table(const typename D::instance& in, const model::ground_problem& g,
                                           check_cache<D>& cache, std::int32_t c, std::uint64_t limit,
                                           CheckLimits&& check_limits) {
    const auto& gc = g.checks[c];
    const std::uint64_t space = cache.space(c);
    if (space > limit)
        throw usage_error("Pre on check '" + g.check_names[gc.kind] + "': its input space has " +
                          std::to_string(space) + " inputs, more than the limit of " + std::to_string(limit) +
                          "; use int, filt or repl for this check");
    std::vector<std::uint8_t> table;
    bool batched = false;
    std::int32_t kind = 0;
    for_each_type<typename D::checks>([&]<class C>(C*) {
        if (kind++ != gc.kind) return;
        if constexpr (batch_precomputed<C, typename D::instance>) {
            auto t0 = std::chrono::steady_clock::now();
            try {
                table = C::precompute(in, gc.object);
            } catch (const std::exception& e) {
                throw check_error("check '" + std::string(C::name) + "' threw in its batch precomputation (object " +
                                  std::to_string(gc.object) + "): " + e.what());
            }
            double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (table.size() != space)
                throw check_error("check '" + std::string(C::name) + "': its batch precomputation returned " +
                                  std::to_string(table.size()) + " results for " + std::to_string(space) + " inputs");
            cache.record_batch(c, table, dt);
            batched = true;
        }
    });
    if (batched) return table;
    table.resize(space);
    std::vector<int> values(gc.inputs.size(), 0);
    // Timed as one batch, and the limits looked at after a stride of inputs that doubles
    // while a stride takes under a millisecond: reading the clock per input took a
    // quarter of the time of a million cheap checks.
    using clock = std::chrono::steady_clock;
    cache.expect_whole_space(c);
    const auto t0 = clock::now();
    auto last = t0;
    std::uint64_t next = 0, stride = 1;
    // The inputs from `tail` on always matter, and whether an input matters depends on
    // earlier inputs only, so an input's canonical form keeps its tail. A block of the
    // inputs that agree before the tail is therefore canonical as a whole, or a copy of
    // the canonical block, which has a smaller key (digits set to 0) and is in the table
    // already. Only the canonical inputs go to the check cache, and a check that reads
    // no read_when input is one block.
    std::size_t tail = values.size();
    while (tail > 0 && gc.inputs[tail - 1].relevant_if < 0) --tail;
    std::uint64_t block = 1;
    for (std::size_t i = tail; i < values.size(); ++i) block *= static_cast<std::uint64_t>(gc.inputs[i].domain());
    for (std::uint64_t k = 0; k < space;) {
        if (k >= next) {
            check_limits();
            const auto now = clock::now();
            stride = now - last < std::chrono::milliseconds(1) ? std::min<std::uint64_t>(2 * stride, 4096) : 1;
            last = now;
            next = k + stride;
        }
        if (k % block == 0) { // the tail is all 0
            if (const std::uint64_t same = gc.canonical_key(values); same != k) {
                assert(same < k && same % block == 0);
                std::copy_n(table.begin() + static_cast<std::ptrdiff_t>(same), block,
                            table.begin() + static_cast<std::ptrdiff_t>(k));
                k += block;
                gc.advance(values, tail);
                continue;
            }
        }
        table[k] = cache.feasible_canonical_untimed(c, k, values);
        ++k;
        gc.advance(values, values.size());
    }
    cache.add_time(c, std::chrono::duration<double>(clock::now() - t0).count());
    return table;
}

namespace detail {
inline model::literal input_literal(const model::check_input& x, int value, bool holds) {
    // The literal "input has value `value`" (holds) or its negation.
    if (x.size == 0) return {x.first, (value == 1) != holds};
    return {x.first + value, !holds};
}
} // namespace detail

/// The clauses (over one state) that forbid every failing input of ground check c.
/// An input that does not matter in a row of the table (a lifted leg's cell for
/// balance: relevant_if) is left out of that row's clauses, and the rows where such an
/// input is not 0 are skipped: they repeat the row with 0 there (legged balance on 4 x 4
/// cells: 83 521 rows of 1 048 576).
inline std::vector<std::vector<model::literal>> support_clauses(const model::ground_check& gc,
                                                                const std::vector<std::uint8_t>& table) {
    std::vector<std::vector<model::literal>> out;
    const std::size_t m = gc.inputs.size();
    if (m == 0) {
        if (!table.empty() && !table[0]) {
            std::vector<model::literal> c;
            for (auto g : gc.guards) c.push_back(!g);
            out.push_back(std::move(c));
        }
        return out;
    }
    std::size_t s = 0; // the support input: largest domain, the last one on ties
    for (std::size_t i = 0; i < m; ++i)
        if (gc.inputs[i].domain() >= gc.inputs[s].domain()) s = i;
    // The support input decides no other input's relevance, so a row's inputs decide
    // which of them matter: a condition is an earlier boolean input, and every input
    // after the support input has a smaller domain than it.
    for ([[maybe_unused]] const auto& x : gc.inputs) assert(x.relevant_if != static_cast<std::int32_t>(s));
    const int ds = gc.inputs[s].domain();
    std::vector<std::uint64_t> stride(m, 1);
    for (std::size_t i = m - 1; i-- > 0;) stride[i] = stride[i + 1] * gc.inputs[i + 1].domain();
    std::uint64_t rest_count = table.size() / ds;
    std::vector<int> rest(m, 0); // value tuple with rest[s] unused
    std::vector<int> pass, fail;
    // Whether input i goes into the clauses of the row `rest`. In a row that is not
    // skipped every input that does not matter is 0, so its condition is read directly.
    const auto counts = [&](std::size_t i) { return gc.relevant(i, rest); };
    for (std::uint64_t r = 0; r < rest_count; ++r) {
        bool repeated = false;
        for (std::size_t i = 0; i < m && !repeated; ++i) repeated = i != s && rest[i] != 0 && !counts(i);
        if (!repeated) {
            std::uint64_t base = 0;
            for (std::size_t i = 0; i < m; ++i)
                if (i != s) base += rest[i] * stride[i];
            pass.clear();
            fail.clear();
            for (int v = 0; v < ds; ++v) (table[base + v * stride[s]] ? pass : fail).push_back(v);
            if (!fail.empty()) {
                std::vector<model::literal> prefix;
                for (auto g : gc.guards) prefix.push_back(!g);
                for (std::size_t i = 0; i < m; ++i)
                    if (i != s && counts(i)) prefix.push_back(detail::input_literal(gc.inputs[i], rest[i], false));
                if (pass.size() + 1 <= fail.size() * prefix.size() + fail.size() || gc.inputs[s].size == 0) {
                    auto c = prefix;
                    for (int v : pass) c.push_back(detail::input_literal(gc.inputs[s], v, true));
                    out.push_back(std::move(c));
                } else {
                    for (int v : fail) {
                        auto c = prefix;
                        c.push_back(detail::input_literal(gc.inputs[s], v, false));
                        out.push_back(std::move(c));
                    }
                }
            }
        }
        for (std::size_t i = m; i-- > 0;) { // next tuple of the other inputs
            if (i == s) continue;
            if (++rest[i] < gc.inputs[i].domain()) break;
            rest[i] = 0;
        }
    }
    return out;
}

} // namespace hybrid::strategy
