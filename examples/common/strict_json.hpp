#pragma once
// Strict reading of JSON instance files, shared by the example domains' loaders.
//
// Every accessor names the field it reads ("legs[2]", "robots[0].ee", "geometry.cell")
// and throws hybrid::input_error with the message "<file>: <field>: <what>" on any
// deviation: a missing or unknown field, a wrong type, a non-integer where an integer
// is due, a number out of range. Nothing here knows a domain.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <hybrid/error.hpp>

namespace strict_json {

using json = nlohmann::json;

[[noreturn]] inline void fail(const std::string& source, const std::string& field, const std::string& what) {
    throw hybrid::input_error(source + ": " + field + ": " + what);
}

/// "parent.key", or "key" at the top level.
inline std::string member_name(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

/// "parent[i]".
inline std::string element_name(const std::string& parent, std::size_t i) {
    return parent + "[" + std::to_string(i) + "]";
}

/// The JSON type of a value, as in "expected an integer, got string".
inline std::string type_of(const json& j) {
    if (j.is_number_float()) return "non-integer number " + j.dump();
    return j.type_name();
}

/// One JSON object whose keys must all be in `known`.
class object {
public:
    object(const json& j, const std::string& source, std::string name, std::initializer_list<std::string_view> known)
        : j_(j), source_(source), name_(std::move(name)) {
        if (!j.is_object())
            fail(source_, name_.empty() ? "(top level)" : name_, "expected an object, got " + type_of(j));
        for (const auto& [key, value] : j.items()) {
            bool ok = false;
            for (std::string_view k : known) ok = ok || k == key;
            if (!ok) fail(source_, field(key), "unknown field");
        }
    }

    /// The member `key`, or nullptr when absent.
    const json* optional(std::string_view key) const {
        const auto it = j_.find(std::string(key));
        return it == j_.end() ? nullptr : &*it;
    }

    const json& required(std::string_view key) const {
        const json* value = optional(key);
        if (!value) fail(source_, field(key), "missing required field");
        return *value;
    }

    std::string field(std::string_view key) const { return member_name(name_, key); }
    const std::string& source() const { return source_; }

private:
    const json& j_;
    std::string source_;
    std::string name_;
};

inline int to_int(const json& j, const std::string& source, const std::string& field) {
    if (!j.is_number_integer()) fail(source, field, "expected an integer, got " + type_of(j));
    constexpr auto lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
    if (j.is_number_unsigned() ? j.get<std::uint64_t>() > std::uint64_t(hi)
                               : (j.get<std::int64_t>() < lo || j.get<std::int64_t>() > hi))
        fail(source, field, "integer " + j.dump() + " is out of range");
    return j.get<int>();
}

inline double to_number(const json& j, const std::string& source, const std::string& field) {
    if (!j.is_number()) fail(source, field, "expected a number, got " + type_of(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(source, field, "number " + j.dump() + " is not finite");
    return v;
}

inline std::string to_string(const json& j, const std::string& source, const std::string& field) {
    if (!j.is_string()) fail(source, field, "expected a string, got " + type_of(j));
    return j.get<std::string>();
}

/// An array; with `size` given, of exactly that many elements.
inline const json& to_array(const json& j, const std::string& source, const std::string& field,
                            std::size_t size = std::size_t(-1)) {
    if (!j.is_array()) fail(source, field, "expected an array, got " + type_of(j));
    if (size != std::size_t(-1) && j.size() != size)
        fail(source, field, "expected " + std::to_string(size) + " elements, got " + std::to_string(j.size()));
    return j;
}

/// A grid cell `[x, y]` of two integers (bounds are the caller's).
template <typename Cell> Cell to_cell(const json& j, const std::string& source, const std::string& field) {
    if (!j.is_array() || j.size() != 2)
        fail(source, field, "expected a cell [x, y], got " + (j.is_array() ? j.dump() : type_of(j)));
    return Cell{to_int(j[0], source, element_name(field, 0)), to_int(j[1], source, element_name(field, 1))};
}

/// "[x, y]", as cells appear in messages.
template <typename Cell> std::string cell_text(const Cell& c) {
    // Appended piecewise: GCC 12 reports a false -Wrestrict for "[" + std::to_string(...).
    std::string text = "[";
    text += std::to_string(c.x);
    text += ", ";
    text += std::to_string(c.y);
    text += ']';
    return text;
}

/// The file name without directory and extension ("ll-03" for "a/b/ll-03.json").
inline std::string stem(const std::string& path) {
    const auto slash = path.find_last_of("/\\");
    std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const auto dot = name.find_last_of('.');
    return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

/// The parsed contents of a JSON file; an unreadable file or invalid JSON is an
/// input_error naming the file (and, for invalid JSON, nlohmann's line and column).
inline json read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw hybrid::input_error(path + ": cannot open file");
    try {
        return json::parse(in);
    } catch (const json::parse_error& e) {
        throw hybrid::input_error(path + ": invalid JSON: " + e.what());
    }
}

} // namespace strict_json
