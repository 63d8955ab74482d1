// strategy/pre.hpp: the precomputed table gives the check's answer on every input, and
// the support clauses forbid exactly the failing inputs of a table, on random small
// checks (booleans and value groups, guards, inputs that matter only when an earlier
// boolean is 1), checked on every assignment of their atoms.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include <hybrid/model/lower.hpp>
#include <hybrid/strategy/pre.hpp>

#include "legged/domain.hpp"
#include "legged/load.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace pre_test {
using hybrid::model::ground_check;
using hybrid::model::literal;

namespace {
/// A random check over `inputs` inputs: each a boolean or a group of 2..4 values, laid
/// out one after the other from atom `guards` on; an input after the first boolean may
/// matter only when an earlier boolean is 1. The atoms below `guards` are its guards.
ground_check random_check(std::mt19937_64& rng, int inputs, int guards, bool boolean_only) {
    ground_check gc;
    for (int g = 0; g < guards; ++g) gc.guards.push_back({g, (rng() & 1) != 0});
    std::int32_t next = guards;
    std::vector<std::int32_t> booleans;
    for (int i = 0; i < inputs; ++i) {
        hybrid::model::check_input x;
        x.first = next;
        x.size = boolean_only || rng() % 2 ? 0 : 2 + static_cast<std::int32_t>(rng() % 3);
        next += x.size == 0 ? 1 : x.size;
        if (!booleans.empty() && rng() % 2) x.relevant_if = booleans[rng() % booleans.size()];
        if (x.size == 0) booleans.push_back(i);
        gc.inputs.push_back(x);
    }
    return gc;
}

/// A random table for gc that gives every input what its canonical form gives, as
/// precompute_table's tables do.
std::vector<std::uint8_t> random_table(std::mt19937_64& rng, const ground_check& gc, unsigned fail_percent) {
    std::uint64_t space = 1;
    for (const auto& x : gc.inputs) space *= static_cast<std::uint64_t>(x.domain());
    std::vector<std::uint8_t> table(space);
    std::vector<int> values(gc.inputs.size(), 0);
    for (std::uint64_t k = 0; k < space; ++k) {
        const std::uint64_t same = gc.canonical_key(values);
        table[k] = same == k ? static_cast<std::uint8_t>(rng() % 100 >= fail_percent) : table[same];
        for (std::size_t i = values.size(); i-- > 0;) {
            if (++values[i] < gc.inputs[i].domain()) break;
            values[i] = 0;
        }
    }
    return table;
}

/// Every assignment of the guards and of one value per input: the clauses hold exactly
/// when a guard is false or the table passes the inputs.
void forbids_exactly_the_failures(const ground_check& gc, const std::vector<std::uint8_t>& table) {
    const auto clauses = hybrid::strategy::support_clauses(gc, table);
    std::int32_t atoms = static_cast<std::int32_t>(gc.guards.size());
    for (const auto& x : gc.inputs) atoms += x.size == 0 ? 1 : x.size;
    std::vector<int> values(gc.inputs.size(), 0);
    for (std::uint64_t k = 0; k < table.size(); ++k) {
        for (std::uint32_t guard_bits = 0; guard_bits < (1u << gc.guards.size()); ++guard_bits) {
            std::vector<bool> atom(static_cast<std::size_t>(atoms), false);
            for (std::size_t g = 0; g < gc.guards.size(); ++g) atom[g] = (guard_bits >> g) & 1u;
            for (std::size_t i = 0; i < gc.inputs.size(); ++i) {
                const auto& x = gc.inputs[i];
                atom[static_cast<std::size_t>(x.size == 0 ? x.first : x.first + values[i])] =
                    x.size != 0 || values[i] == 1;
            }
            const auto holds = [&](literal l) { return atom[static_cast<std::size_t>(l.index)] != l.negated; };
            bool guarded = true;
            for (auto g : gc.guards) guarded = guarded && holds(g);
            bool all = true;
            for (const auto& c : clauses) {
                bool some = false;
                for (auto l : c) some = some || holds(l);
                all = all && some;
            }
            CAPTURE(k, guard_bits);
            REQUIRE(all == (!guarded || table[k] != 0));
        }
        for (std::size_t i = values.size(); i-- > 0;) {
            if (++values[i] < gc.inputs[i].domain()) break;
            values[i] = 0;
        }
    }
}
} // namespace

TEST_CASE("pre: the table of every legged check gives the check's answer on every input") {
    // Balance reads each leg's cell only when the leg is grounded (read_when): the table
    // copies those inputs' blocks from the canonical ones, which the check evaluates.
    const auto in = legged::parse_instance(nlohmann::json::parse(R"({"domain": "legged", "width": 3, "height": 3,
        "blocked": [[2, 2]], "legs": [[0, 0], [2, 0], [0, 2], [1, 2]], "cm": [1, 1], "goal": [1, 0],
        "horizon": 2})"),
                                           "3x3");
    const auto g = hybrid::model::lower<legged::domain>(in);
    hybrid::statistics stats;
    stats.checks.resize(g.check_names.size());
    hybrid::strategy::check_cache<legged::domain> cache(in, g, stats);
    for (std::int32_t c = 0; c < static_cast<std::int32_t>(g.checks.size()); ++c) {
        const auto& gc = g.checks[c];
        const auto table = hybrid::strategy::precompute_table<legged::domain>(in, g, cache, c, 1u << 24, [] {});
        std::vector<int> values(gc.inputs.size(), 0);
        std::uint64_t failing = 0;
        for (std::uint64_t k = 0; k < table.size(); ++k) {
            const bool passes = hybrid::model::evaluate_check<legged::domain>(in, gc.kind, gc.object, values);
            if (table[k] != passes) {
                CAPTURE(c, k);
                REQUIRE(table[k] == passes);
            }
            failing += !passes;
            for (std::size_t i = values.size(); i-- > 0;) {
                if (++values[i] < gc.inputs[i].domain()) break;
                values[i] = 0;
            }
        }
        CHECK(failing > 0);
        CHECK(failing < table.size());
    }
}

TEST_CASE("pre: the support clauses forbid exactly the failing inputs of random checks") {
    std::mt19937_64 rng(20261220);
    for (int round = 0; round < 300; ++round) {
        const int inputs = 1 + static_cast<int>(rng() % 4), guards = static_cast<int>(rng() % 2);
        const bool boolean_only = round % 5 == 0;
        const auto gc = random_check(rng, inputs, guards, boolean_only);
        const auto table = random_table(rng, gc, static_cast<unsigned>(rng() % 101));
        CAPTURE(round, inputs, guards, boolean_only);
        forbids_exactly_the_failures(gc, table);
    }
}

TEST_CASE("pre: an input that does not matter is left out of the clauses") {
    // Input 0 a boolean, input 1 a group of 3 that matters only when input 0 is 1, input 2
    // (the support input: the last of the largest) a group of 3. Fails wherever input 2 is 0.
    ground_check gc;
    gc.inputs = {{0, 0, -1}, {1, 3, 0}, {4, 3, -1}};
    std::vector<std::uint8_t> table(2 * 3 * 3);
    for (std::size_t k = 0; k < table.size(); ++k) table[k] = k % 3 != 0;
    const auto clauses = hybrid::strategy::support_clauses(gc, table);
    // One clause for the row with input 0 false, which leaves input 1 out (input 0 is 1
    // or input 2 is not 0), and one per row with input 0 true (input 0 is 0, or input 1
    // is not this row's value, or input 2 is 1 or 2).
    REQUIRE(clauses.size() == 4);
    REQUIRE(clauses[0].size() == 2);
    for (std::size_t c = 1; c < 4; ++c) REQUIRE(clauses[c].size() == 4);
    forbids_exactly_the_failures(gc, table);
}

} // namespace pre_test
