#pragma once
// Warehouse instance files, read with the library's strict instance reader.
#include <array>
#include <string>

#include <hybrid_tools/cli/instance_reader.hpp>

#include "warehouse.hpp"

namespace warehouse {

inline instance load_instance(const std::string& path) {
    hybrid::cli::instance_reader r(path);
    instance in;
    in.name = r.stem();
    in.width = r.integer("width", 1, 20);
    in.height = r.integer("height", 1, 20);
    auto index = [&](std::array<int, 2> c) { return in.cell(c[0], c[1]); };
    in.robot = index(r.cell("robot", in.width, in.height));
    for (auto c : r.cells("parcels", in.width, in.height)) in.parcels.push_back(index(c));
    for (std::size_t p = 0; p < in.parcels.size(); ++p)
        in.weights.push_back(r.number("weight" + std::to_string(p), 0, 1000, 1.0));
    in.dock = index(r.cell("dock", in.width, in.height));
    for (auto c : r.cells("shelves", in.width, in.height)) in.shelves.push_back(index(c));
    in.clearance = r.number("clearance", 0, 100);
    in.capacity = r.number("capacity", 0, 1000);
    in.horizon = r.integer("horizon", 0, 100);
    r.finish();
    return in;
}

} // namespace warehouse
