#pragma once
// DIMACS CNF in and out. The reader accepts the format as the SAT competitions write it
// (comment lines `c …`, one header `p cnf V C`, clauses ending in 0 and free to span
// lines, SATLIB's trailing `%` marker) and rejects anything else with a hybrid::input_error
// "<source>:<line>: <what>" — it never crashes on bad input.
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "../error.hpp"
#include "types.hpp"

namespace hybrid::sat {

struct cnf {
    var num_vars = 0;
    std::vector<std::vector<lit>> clauses;
};

namespace detail {
class dimacs_reader {
public:
    dimacs_reader(std::istream& in, std::string_view source) : in_(in), source_(source) {}

    cnf read() {
        cnf result;
        std::int64_t declared_clauses = -1;
        std::vector<lit> clause;
        int clause_line = 0;
        for (;;) {
            skip_space();
            const int c = in_.peek();
            if (c == std::char_traits<char>::eof() || c == '%') break;
            if (c == 'c') {
                skip_line();
            } else if (c == 'p') {
                if (declared_clauses >= 0) fail("duplicate header 'p cnf'");
                in_.get();
                if (word() != "cnf") fail("expected 'p cnf <variables> <clauses>'");
                const std::int64_t v = number("the number of variables");
                const std::int64_t n = number("the number of clauses");
                if (v < 0 || n < 0) fail("negative count in the header");
                if (v >= (std::int64_t{1} << 30)) fail("too many variables: " + std::to_string(v));
                skip_blanks();
                if (in_.peek() != '\n' && in_.peek() != std::char_traits<char>::eof())
                    fail("unexpected text after the header 'p cnf " + std::to_string(v) + " " + std::to_string(n) +
                         "'");
                result.num_vars = static_cast<var>(v);
                declared_clauses = n;
            } else if (c == '-' || (c >= '0' && c <= '9')) {
                if (declared_clauses < 0) fail("clause before the header 'p cnf <variables> <clauses>'");
                const std::int64_t x = number("a literal");
                if (clause.empty()) clause_line = line_;
                if (x == 0) {
                    if (static_cast<std::int64_t>(result.clauses.size()) >= declared_clauses)
                        fail("more clauses than the " + std::to_string(declared_clauses) + " declared");
                    result.clauses.push_back(std::move(clause));
                    clause.clear();
                    continue;
                }
                if (x > result.num_vars || -x > result.num_vars)
                    fail("literal " + std::to_string(x) + " exceeds the " + std::to_string(result.num_vars) +
                         " declared variables");
                clause.push_back(lit::from_dimacs(static_cast<int>(x)));
            } else {
                fail("unexpected '" + word() + "'");
            }
        }
        if (declared_clauses < 0) fail("missing header 'p cnf <variables> <clauses>'");
        if (!clause.empty())
            fail("the last clause (from line " + std::to_string(clause_line) + ") has no terminating 0");
        if (static_cast<std::int64_t>(result.clauses.size()) < declared_clauses)
            fail(std::to_string(result.clauses.size()) + " clauses, fewer than the " +
                 std::to_string(declared_clauses) + " declared");
        return result;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw input_error(std::string(source_) + ":" + std::to_string(line_) + ": " + what);
    }
    void skip_space() {
        for (int c = in_.peek(); c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
             c = in_.peek()) {
            if (c == '\n') ++line_;
            in_.get();
        }
    }
    void skip_blanks() {
        for (int c = in_.peek(); c == ' ' || c == '\t' || c == '\r'; c = in_.peek()) in_.get();
    }
    void skip_line() {
        for (int c = in_.peek(); c != '\n' && c != std::char_traits<char>::eof(); c = in_.peek()) in_.get();
    }
    std::string word() {
        skip_blanks();
        std::string w;
        for (int c = in_.peek(); c != std::char_traits<char>::eof() && c != ' ' && c != '\t' && c != '\r' && c != '\n';
             c = in_.peek()) {
            w.push_back(static_cast<char>(in_.get()));
            if (w.size() > 40) break;
        }
        return w;
    }
    std::int64_t number(const char* what) {
        skip_blanks();
        const std::string w = word();
        std::size_t i = 0;
        bool negative = false;
        if (i < w.size() && w[i] == '-') {
            negative = true;
            ++i;
        }
        if (i == w.size())
            fail(w.empty() ? std::string("expected ") + what : "expected " + std::string(what) + ", found '" + w + "'");
        std::int64_t x = 0;
        for (; i < w.size(); ++i) {
            if (w[i] < '0' || w[i] > '9') fail("expected " + std::string(what) + ", found '" + w + "'");
            x = 10 * x + (w[i] - '0');
            if (x > std::numeric_limits<std::int32_t>::max()) fail("integer overflow in '" + w + "'");
        }
        return negative ? -x : x;
    }

    std::istream& in_;
    std::string_view source_;
    int line_ = 1;
};
} // namespace detail

/// Reads a DIMACS CNF; `source_name` names the input in error messages.
inline cnf read_dimacs(std::istream& in, std::string_view source_name) {
    return detail::dimacs_reader(in, source_name).read();
}

/// Writes clauses over variables 0..num_vars-1 in DIMACS.
inline void write_dimacs(std::ostream& out, var num_vars, std::span<const std::vector<lit>> clauses) {
    out << "p cnf " << num_vars << ' ' << clauses.size() << '\n';
    for (const auto& clause : clauses) {
        for (lit l : clause) out << l.to_dimacs() << ' ';
        out << "0\n";
    }
}

inline void write_dimacs(std::ostream& out, const cnf& formula) {
    write_dimacs(out, formula.num_vars, std::span<const std::vector<lit>>(formula.clauses));
}

/// Adds every clause of a CNF to a solver (any type with reserve_vars and add_clause);
/// false when the formula is found unsat on the way.
template <class Solver> bool load(Solver& s, const cnf& formula) {
    s.reserve_vars(formula.num_vars);
    bool ok = true;
    for (const auto& clause : formula.clauses) ok = s.add_clause(std::span<const lit>(clause)) && ok;
    return ok;
}

} // namespace hybrid::sat
