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

#include <hybrid/sat.hpp>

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
        << "c propagations       " << st.propagations << "  (" << static_cast<std::uint64_t>(st.propagations / seconds) << "/s)\n"
        << "c conflicts          " << st.conflicts << '\n'
        << "c restarts           " << st.restarts << '\n'
        << "c learnt clauses     " << st.learnt_clauses << "  (" << st.learnt_literals << " literals, "
        << st.minimised_literals << " minimised away)\n"
        << "c reductions         " << st.reductions << "  (" << st.removed_clauses << " clauses removed)\n"
        << "c solve seconds      " << st.seconds << '\n';
}

[[noreturn]] void usage_error(const std::string& what) {
    std::cerr << "hybrid-sat: " << what << "\nusage: hybrid-sat FILE.cnf [--enumerate N] [--luby] [--timeout S]\n";
    std::exit(1);
}

template <class T>
T parse_number(std::string_view flag, const char* text) {
    T x{};
    const std::string_view s(text);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec != std::errc{} || end != s.data() + s.size() || x < 0)
        usage_error("option " + std::string(flag) + " expects a non-negative number, not '" + std::string(s) + "'");
    return x;
}

} // namespace

int main(int argc, char** argv) {
    std::string file;
    bool enumerate = false;
    std::uint64_t max_models = 0;
    config settings;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a(argv[i]);
        auto value = [&]() -> const char* {
            if (i + 1 >= argc) usage_error("option " + std::string(a) + " needs a value");
            return argv[++i];
        };
        if (a == "--enumerate") {
            enumerate = true;
            max_models = parse_number<std::uint64_t>(a, value());
        } else if (a == "--luby") {
            settings.restarts = restart_policy::luby;
        } else if (a == "--timeout") {
            settings.time_limit = parse_number<double>(a, value());
        } else if (a.starts_with("-") && a.size() > 1) {
            usage_error("unknown option '" + std::string(a) + "'");
        } else if (file.empty()) {
            file = a;
        } else {
            usage_error("more than one input file");
        }
    }
    if (file.empty()) usage_error("no input file");

    cnf formula;
    try {
        if (file == "-") {
            formula = read_dimacs(std::cin, "<stdin>");
        } else {
            std::ifstream in(file);
            if (!in) {
                std::cerr << "hybrid-sat: cannot open '" << file << "'\n";
                return 1;
            }
            formula = read_dimacs(in, file);
        }
    } catch (const hybrid::input_error& e) {
        std::cerr << "hybrid-sat: " << e.what() << '\n';
        return 1;
    }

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
