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

/// For every input assignment of k = 0..max_k inputs: one extension (none where
/// at-most-one forbids the input), with `some` true iff an input is.
template <class Encode> void check_some(Encode encode, bool amo, int max_k) {
    for (int k = 0; k <= max_k; ++k) {
        clause_buffer buf;
        std::vector<lit> x;
        for (int i = 0; i < k; ++i) x.push_back(lit::positive(buf.new_var()));
        const lit some = encode(buf, x);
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

TEST_CASE("ladder: 'some x' defined exactly, with and without at-most-one") {
    for (bool amo : {false, true})
        check_some([amo](clause_buffer& b, const std::vector<lit>& x) { return encode::ladder(b, x, amo); }, amo, 7);
}

TEST_CASE("product: at-most-one with 'some x' defined exactly") {
    check_some([](clause_buffer& b, const std::vector<lit>& x) { return encode::product(b, x); }, true, 12);
}

TEST_CASE("product: one true input turns every other false by unit propagation") {
    for (int k : {4, 7, 16, 30}) {
        clause_buffer buf;
        std::vector<lit> x;
        for (int i = 0; i < k; ++i) x.push_back(lit::positive(buf.new_var()));
        encode::product(buf, x);
        for (int i = 0; i < k; ++i) {
            CAPTURE(k, i);
            sat::solver<> s({.conflict_limit = 0});
            s.reserve_vars(buf.num_vars);
            for (std::size_t c = 0; c < buf.size(); ++c) s.add_clause(buf.clause(c));
            s.add_clause({x[i]});
            s.solve(); // propagates the units at level 0 before its first decision
            for (int j = 0; j < k; ++j)
                if (j != i) CHECK(s.value(x[j]) == sat::lbool::false_);
        }
    }
}

TEST_CASE("some_of: the ladder below product_threshold inputs, the product encoding from it on") {
    const auto vars_of = [](std::size_t k, bool amo) {
        clause_buffer buf;
        std::vector<lit> x;
        for (std::size_t i = 0; i < k; ++i) x.push_back(lit::positive(buf.new_var()));
        encode::some_of(buf, x, amo);
        return buf.num_vars - static_cast<sat::var>(k);
    };
    const std::size_t t = encode::product_threshold;
    CHECK(vars_of(t - 1, true) == static_cast<sat::var>(t - 2)); // a ladder: k - 1 registers
    CHECK(vars_of(t, true) < static_cast<sat::var>(t - 1));
    CHECK(vars_of(100, true) < 40);
    CHECK(vars_of(100, false) == 99); // without at-most-one, always the ladder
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
