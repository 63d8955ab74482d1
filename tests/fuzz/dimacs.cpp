// Fuzz target: hybrid::sat::read_dimacs on arbitrary bytes. A hybrid::input_error is
// the expected answer to bad input; any other exception or a crash is a finding.
// A small formula that parses is also solved, and the answer verified: a model
// must satisfy every clause, and "unsat" is confirmed by trying every assignment.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include <hybrid/sat.hpp>

#include "finding.hpp"

namespace {

bool satisfies(const hybrid::sat::cnf& f, std::uint64_t assignment) {
    for (const auto& clause : f.clauses) {
        bool sat = false;
        for (auto l : clause) sat = sat || (((assignment >> l.variable()) & 1u) != 0) != l.negated();
        if (!sat) return false;
    }
    return true;
}

void verify_answer(const hybrid::sat::cnf& f) {
    using namespace hybrid::sat;
    solver<> s;
    const bool loaded = load(s, f);
    const result r = loaded ? s.solve() : result::unsat;
    if (r == result::sat) {
        for (const auto& clause : f.clauses) {
            bool sat = false;
            for (auto l : clause) sat = sat || s.model_value(l) == lbool::true_;
            if (!sat) fuzz::finding("the model violates a clause");
        }
    } else if (r == result::unsat) {
        if (f.num_vars <= 16)
            for (std::uint64_t a = 0; a < (std::uint64_t{1} << f.num_vars); ++a)
                if (satisfies(f, a)) fuzz::finding("unsat, but an assignment satisfies every clause");
    } else {
        fuzz::finding("no answer without any limit");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    hybrid::sat::cnf f;
    try {
        f = hybrid::sat::read_dimacs(in, "fuzz.cnf");
    } catch (const hybrid::input_error& e) {
        fuzz::require_located(e.what(), "fuzz.cnf:");
        return 0;
    }
    if (f.num_vars <= 40 && f.clauses.size() <= 400) verify_answer(f);
    return 0;
}
