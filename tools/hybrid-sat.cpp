// hybrid-sat FILE.cnf [--enumerate N] [--luby] [--timeout S]
//
// Solves a DIMACS CNF with hybrid::sat::solver and prints the SAT-competition output:
// `c` lines with statistics, then `s SATISFIABLE` and `v … 0` lines, `s UNSATISFIABLE`
// or `s UNKNOWN`; the exit code is 10, 20 or 0. With --enumerate N it counts up to N
// models (0: all), prints a `v` block per model and `c models K`. Bad input or an
// unknown option: a message on stderr and exit code 1.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <hybrid/sat.hpp>
#include <hybrid_tools/cli/command_line.hpp>
#include <hybrid_tools/cli/errors.hpp>

namespace {

using namespace hybrid::sat;

void print_model(std::ostream& out, const solver<>& s) {
    std::string line = "v";
    char item[16];
    for (var v = 0; v < s.num_vars(); ++v) {
        item[0] = ' ';
        const int d = s.model_value(v) == lbool::true_ ? v + 1 : -(v + 1);
        const auto length = static_cast<std::size_t>(std::to_chars(item + 1, item + sizeof item, d).ptr - item);
        if (line.size() + length > 78) {
            out << line << '\n';
            line = "v";
        }
        line.append(item, length);
    }
    out << line << " 0\n";
}

void print_statistics(std::ostream& out, const statistics& st) {
    const double seconds = st.seconds > 0 ? st.seconds : 1e-9;
    out << "c decisions          " << st.decisions << '\n'
        << "c propagations       " << st.propagations << "  (" << static_cast<std::uint64_t>(st.propagations / seconds)
        << "/s)\n"
        << "c conflicts          " << st.conflicts << '\n'
        << "c restarts           " << st.restarts << '\n'
        << "c learnt clauses     " << st.learnt_clauses << "  (" << st.learnt_literals << " literals, "
        << st.minimised_literals << " minimised away)\n"
        << "c reductions         " << st.reductions << "  (" << st.removed_clauses << " clauses removed)\n"
        << "c solve seconds      " << st.seconds << '\n';
}

/// The formula of FILE ("-": standard input).
cnf read_formula(const std::string& file) {
    if (file == "-") return read_dimacs(std::cin, "<stdin>");
    std::ifstream in(file);
    if (!in) throw hybrid::input_error("cannot open '" + file + "'");
    return read_dimacs(in, file);
}

int solve(int argc, char** argv) {
    hybrid::cli::command_line cl(
        "hybrid-sat", "hybrid-sat FILE.cnf [--enumerate N] [--luby] [--timeout S]",
        "Solves a DIMACS CNF (FILE.cnf, or - for standard input) and prints the SAT-competition\n"
        "output: s SATISFIABLE with v ... 0 lines (exit code 10), s UNSATISFIABLE (20) or\n"
        "s UNKNOWN (0). Bad input: a message with the line number, exit code 1.");
    std::vector<std::string> files;
    std::string enumerate_text, timeout_text;
    bool luby = false;
    cl.operands("FILE.cnf", files, "the formula");
    cl.value("--enumerate", enumerate_text, "N", "count up to N models (0: all), printing a v block per model");
    cl.flag("--luby", luby, "Luby restarts instead of the default schedule");
    cl.value("--timeout", timeout_text, "S", "seconds for the search (then s UNKNOWN)");
    cl.parse(argc, argv);
    if (files.empty()) throw hybrid::cli::command_line_error("no input file");
    if (files.size() > 1) throw hybrid::cli::command_line_error("more than one input file");

    const bool enumerate = !enumerate_text.empty();
    const std::uint64_t max_models =
        enumerate ? hybrid::cli::number<std::uint64_t>("--enumerate", enumerate_text, "a non-negative number") : 0;
    config settings;
    if (luby) settings.restarts = restart_policy::luby;
    if (!timeout_text.empty()) {
        settings.time_limit = hybrid::cli::number<double>("--timeout", timeout_text, "a non-negative number");
        if (settings.time_limit < 0)
            throw hybrid::cli::command_line_error("--timeout expects a non-negative number, not '" + timeout_text +
                                                  "'");
    }
    const cnf formula = read_formula(files.front());

    std::ios::sync_with_stdio(false);
    std::cout << "c hybrid-sat: " << formula.num_vars << " variables, " << formula.clauses.size() << " clauses\n";
    solver<> s(settings);
    load(s, formula);

    if (enumerate) {
        const std::uint64_t models = s.enumerate({}, max_models, [&](const solver<>& m) {
            print_model(std::cout, m);
            return true;
        });
        print_statistics(std::cout, s.stats());
        std::cout << "c models " << models << '\n';
        const bool complete = !s.okay() || (max_models != 0 && models == max_models);
        if (models > 0) {
            std::cout << "s SATISFIABLE\n";
            return 10;
        }
        std::cout << (complete ? "s UNSATISFIABLE\n" : "s UNKNOWN\n");
        return complete ? 20 : 0;
    }

    const result r = s.solve();
    print_statistics(std::cout, s.stats());
    switch (r) {
    case result::sat:
        std::cout << "s SATISFIABLE\n";
        print_model(std::cout, s);
        return 10;
    case result::unsat:
        std::cout << "s UNSATISFIABLE\n";
        return 20;
    default:
        std::cout << "s UNKNOWN\n";
        return 0;
    }
}

} // namespace

int main(int argc, char** argv) {
    return hybrid::cli::run_tool("hybrid-sat", [&] { return solve(argc, argv); });
}
