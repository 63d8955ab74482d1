#pragma once
// Reads the check truth tables of tests/data/reference/tables (format in its README.md).
#include <array>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "support/data.hpp"

struct truth_row {
    std::array<int, 4> cells; // x0 y0 x1 y1
    int value;                // 1 passes, 0 fails
};

inline std::vector<truth_row> read_truth_table(const std::string& name) {
    std::ifstream in(test_support::reference_file("tables/" + name));
    REQUIRE(in);
    std::vector<truth_row> rows;
    truth_row r;
    while (in >> r.cells[0] >> r.cells[1] >> r.cells[2] >> r.cells[3] >> r.value) rows.push_back(r);
    return rows;
}
