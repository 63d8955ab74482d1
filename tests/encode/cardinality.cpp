// encode/cardinality.hpp against brute force: for every assignment of the
// inputs, exactly one extension to the auxiliary variables satisfies the
// clauses (or none, where at-most-one forbids the input), and in it the
// returned literal has the value its definition says.
#include <catch2/catch.hpp>

#include <bit>

#include <hybrid/encode/cardinality.hpp>
#include <hybrid/sat/solver.hpp>

// A namespace per file: the folder's tests build as one unit.
namespace cardinality_test {
using namespace hybrid;
using encode::clause_buffer;
using sat::lit;

namespace {
/// The models of `buf` with inputs 0..k-1 fixed to `inputs` (all variables), at most 3.
std::vector<std::vector<sat::lbool>> models(const clause_buffer& buf, int k, std::uint32_t inputs) {
    sat::solver<> s;
    s.reserve_vars(buf.num_vars);
    for (std::size_t i = 0; i < buf.size(); ++i) s.add_clause(buf.clause(i));
    for (int i = 0; i < k; ++i) s.add_clause({lit::make(i, !(inputs >> i & 1u))});
    std::vector<std::vector<sat::lbool>> out;
    s.enumerate({}, 3, [&](const sat::solver<>& m) {
        out.push_back(m.model());
        return true;
    });
    return out;
}
bool value(const std::vector<sat::lbool>& m, lit l) { return (m[l.variable()] == sat::lbool::true_) != l.negated(); }
} // namespace

TEST_CASE("ladder: 'some x' defined exactly, with and without at-most-one") {
    for (bool amo : {false, true})
        for (int k = 0; k <= 7; ++k) {
            clause_buffer buf;
            std::vector<lit> x;
            for (int i = 0; i < k; ++i) x.push_back(lit::positive(buf.new_var()));
            lit some = encode::ladder(buf, x, amo);
            for (std::uint32_t in = 0; in < (1u << k); ++in) {
                CAPTURE(amo, k, in);
                auto ms = models(buf, k, in);
                const int ones = std::popcount(in);
                if (amo && ones > 1) {
                    CHECK(ms.empty());
                    continue;
                }
                REQUIRE(ms.size() == 1);
                CHECK(value(ms[0], some) == (ones > 0));
            }
        }
}

TEST_CASE("conjunction: defined exactly") {
    for (int k = 1; k <= 5; ++k) {
        clause_buffer buf;
        std::vector<lit> x;
        for (int i = 0; i < k; ++i) x.push_back(lit::make(buf.new_var(), i % 2 == 1)); // mixed signs
        lit f = encode::conjunction(buf, x);
        for (std::uint32_t in = 0; in < (1u << k); ++in) {
            auto ms = models(buf, k, in);
            REQUIRE(ms.size() == 1);
            bool all = true;
            for (auto l : x) all = all && value(ms[0], l);
            CHECK(value(ms[0], f) == all);
        }
    }
}

} // namespace cardinality_test
