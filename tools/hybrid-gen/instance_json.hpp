#pragma once
// Instance files as the generator writes them: the fields in the order of
// docs/domains/*.md ("Instance file"), on one line with ", " and ": " between
// items, as the shipped instances are written.
#include <array>
#include <charconv>
#include <string>

#include <nlohmann/json.hpp>

#include "legged/instance.hpp"
#include "manipulation/instance.hpp"

namespace hybrid_gen {

using ordered_json = nlohmann::ordered_json;

/// The shortest text that reads back as `x`, with ".0" on whole numbers.
inline std::string number_text(double x) {
    std::array<char, 32> buf{};
    const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), x).ptr;
    std::string s(buf.data(), end);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

inline std::string format(const ordered_json& j) {
    std::string out;
    if (j.is_object()) {
        out += '{';
        for (auto it = j.begin(); it != j.end(); ++it)
            out += (it == j.begin() ? "" : ", ") + ordered_json(it.key()).dump() + ": " + format(it.value());
        out += '}';
    } else if (j.is_array()) {
        out += '[';
        for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + format(j[i]);
        out += ']';
    } else if (j.is_number_float()) {
        out += number_text(j.get<double>());
    } else {
        out += j.dump();
    }
    return out;
}

template <class Cell> ordered_json cell_json(Cell c) { return ordered_json::array({c.x, c.y}); }

template <class Cell> ordered_json cells_json(const auto& cells) {
    ordered_json a = ordered_json::array();
    for (const Cell& c : cells) a.push_back(cell_json(c));
    return a;
}

inline ordered_json point_json(const Eigen::Vector3d& p) { return ordered_json::array({p.x(), p.y(), p.z()}); }

inline ordered_json to_json(const legged::instance& in) {
    ordered_json j;
    j["domain"] = "legged";
    j["name"] = in.name;
    j["width"] = in.width;
    j["height"] = in.height;
    j["blocked"] = cells_json<legged::cell>(in.blocked);
    j["legs"] = cells_json<legged::cell>(in.legs);
    j["cm"] = cell_json(in.cm);
    j["goal"] = cell_json(in.goal);
    j["horizon"] = in.horizon;
    return j; // the default geometry, left out
}

inline ordered_json to_json(const manipulation::instance& in) {
    ordered_json j;
    j["domain"] = "manipulation";
    j["name"] = in.name;
    j["width"] = in.width;
    j["height"] = in.height;
    j["blocked"] = cells_json<manipulation::cell>(in.blocked);
    j["robots"] = ordered_json::array();
    for (const auto& r : in.robots) {
        ordered_json o;
        o["shoulder"] = point_json(r.shoulder);
        o["ee"] = cell_json(r.ee);
        j["robots"].push_back(o);
    }
    j["rods"] = ordered_json::array();
    for (const auto& r : in.rods) {
        ordered_json o;
        o["cells"] = cells_json<manipulation::cell>(r.cells);
        o["goal"] = cells_json<manipulation::cell>(r.goal);
        j["rods"].push_back(o);
    }
    j["obstacles"] = ordered_json::array();
    for (const auto& o : in.obstacles) {
        ordered_json c;
        c["p"] = point_json(o.p);
        c["q"] = point_json(o.q);
        c["radius"] = o.radius;
        j["obstacles"].push_back(c);
    }
    j["horizon"] = in.horizon;
    return j; // the default geometry, left out
}

} // namespace hybrid_gen
