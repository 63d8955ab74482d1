// DIMACS input and output (sat/dimacs.hpp): every error names its line.
#include <catch2/catch.hpp>

#include <sstream>

#include "sat/internals.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace dimacs_test {
using namespace sat_test;

namespace {
cnf parse(const std::string& text) {
    std::istringstream in(text);
    return read_dimacs(in, "test.cnf");
}
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const hybrid::input_error& e) {
        return e.what();
    }
    return "no error";
}
} // namespace

TEST_CASE("reading a well-formed file", "[sat][dimacs]") {
    const cnf f = parse("c a comment\np cnf 3 3\n1 -2 0\n2 3\n -1 0 c trailing\n0\n%\n0\n");
    CHECK(f.num_vars == 3);
    REQUIRE(f.clauses.size() == 3);
    CHECK(f.clauses[0] == std::vector<lit>{L(1), L(-2)});
    CHECK(f.clauses[1] == std::vector<lit>{L(2), L(3), L(-1)});
    CHECK(f.clauses[2].empty());
}

TEST_CASE("write then read gives the same formula", "[sat][dimacs]") {
    std::mt19937_64 rng(1);
    cnf f{9, random_formula(rng, 9, 40)};
    std::ostringstream out;
    write_dimacs(out, f);
    const cnf g = parse(out.str());
    CHECK(g.num_vars == f.num_vars);
    CHECK(g.clauses == f.clauses);
}

TEST_CASE("every malformed input is an input_error naming its line", "[sat][dimacs]") {
    CHECK(error_of("c only a comment\n") == "test.cnf:2: missing header 'p cnf <variables> <clauses>'");
    CHECK(error_of("1 2 0\n") == "test.cnf:1: clause before the header 'p cnf <variables> <clauses>'");
    CHECK(error_of("p cnf 2 1\np cnf 2 1\n1 0\n") == "test.cnf:2: duplicate header 'p cnf'");
    CHECK(error_of("p cnf 2 1\n1 x 0\n") == "test.cnf:2: unexpected 'x'");
    CHECK(error_of("p cnf 2 1\n1 2a 0\n") == "test.cnf:2: expected a literal, found '2a'");
    CHECK(error_of("p cnf 2 1\n\n1 3 0\n") == "test.cnf:3: literal 3 exceeds the 2 declared variables");
    CHECK(error_of("p cnf 2 1\n1 -3 0\n") == "test.cnf:2: literal -3 exceeds the 2 declared variables");
    CHECK(error_of("p cnf 2 1\n1 0\n2 0\n") == "test.cnf:3: more clauses than the 1 declared");
    CHECK(error_of("p cnf 2 2\n1 0\n") == "test.cnf:3: 1 clauses, fewer than the 2 declared");
    CHECK(error_of("p cnf 2 1\n1\n2\n") == "test.cnf:4: the last clause (from line 2) has no terminating 0");
    CHECK(error_of("p cnf 2 1\n99999999999 0\n") == "test.cnf:2: integer overflow in '99999999999'");
    CHECK(error_of("p cnf 99999999999 1\n") == "test.cnf:1: integer overflow in '99999999999'");
    CHECK(error_of("p dnf 2 1\n") == "test.cnf:1: expected 'p cnf <variables> <clauses>'");
    CHECK(error_of("p cnf 2\n1 0\n") == "test.cnf:1: expected the number of clauses");
    CHECK(error_of("p cnf 2 1 7\n1 0\n") == "test.cnf:1: unexpected text after the header 'p cnf 2 1'");
    CHECK(error_of("p cnf -2 1\n") == "test.cnf:1: negative count in the header");
    CHECK(error_of("p cnf 2 1\n1 - 0\n") == "test.cnf:2: expected a literal, found '-'");
    CHECK(error_of("p cnf 2 1\n1 0 # x\n") == "test.cnf:2: unexpected '#'");
}

TEST_CASE("random bytes never crash the reader", "[sat][dimacs]") {
    std::mt19937_64 rng(2);
    const std::string alphabet = "p cnf 0123456789-\n c%x\t";
    for (int round = 0; round < 3000; ++round) {
        std::string text = round % 2 ? "p cnf 5 3\n" : "";
        const std::size_t length = rng() % 40;
        for (std::size_t i = 0; i < length; ++i) text.push_back(alphabet[rng() % alphabet.size()]);
        try {
            const cnf f = parse(text);
            for (const auto& c : f.clauses)
                for (lit l : c) REQUIRE(l.variable() < f.num_vars);
        } catch (const hybrid::input_error& e) {
            REQUIRE(std::string(e.what()).rfind("test.cnf:", 0) == 0);
        }
    }
}

} // namespace dimacs_test
