#pragma once
// --dump-check: a two-cell check's whole input table, in the format of
// tests/data/reference/tables/README.md: `x0 y0 x1 y1 0|1`, lexicographic order of
// (x0, y0, x1, y1), every pair of cells of a width x height grid included.
#include <ostream>
#include <string>
#include <vector>

#include <hybrid/error.hpp>

namespace hybrid_plan {

template <class Cell, class Passes>
void print_cell_pair_table(std::ostream& out, int width, int height, Passes passes) {
    for (int x0 = 0; x0 < width; ++x0)
        for (int y0 = 0; y0 < height; ++y0)
            for (int x1 = 0; x1 < width; ++x1)
                for (int y1 = 0; y1 < height; ++y1)
                    out << x0 << ' ' << y0 << ' ' << x1 << ' ' << y1 << ' '
                        << (passes(Cell{x0, y0}, Cell{x1, y1}) ? '1' : '0') << '\n';
}

/// The error for a --dump-check NAME that names no two-cell check of the
/// domain: either not a check at all, or a check over more than two cells.
[[noreturn]] inline void refuse_dump_check(const std::string& name, const std::vector<std::string>& checks,
                                           const std::string& two_cell_checks) {
    std::string known;
    for (const auto& c : checks) known += (known.empty() ? "" : ", ") + c;
    for (const auto& c : checks)
        if (c == name)
            throw hybrid::usage_error(
                "--dump-check: check '" + name +
                "' is not a two-cell check, it has no x0 y0 x1 y1 table (two-cell checks: " + two_cell_checks + ")");
    throw hybrid::usage_error("--dump-check: the domain has no check '" + name + "' (its checks: " + known + ")");
}

} // namespace hybrid_plan
