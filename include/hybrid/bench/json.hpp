#pragma once
// The JSON the benchmark writes: one flat object per line (numbers, strings,
// booleans, and arrays of such objects). Written by hand, read back with
// Boost.PropertyTree, so that the facility needs nothing beyond Boost.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "../error.hpp"

namespace hybrid::bench {

/// Builds one JSON object, field by field, in the order given.
class json_object {
public:
    json_object& add(std::string_view key, std::string_view value) { return raw(key, quote(value)); }
    json_object& add(std::string_view key, const char* value) { return add(key, std::string_view(value)); }
    json_object& add(std::string_view key, bool value) { return raw(key, value ? "true" : "false"); }
    json_object& add(std::string_view key, double value) {
        if (!std::isfinite(value)) return raw(key, "null");
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", value);
        return raw(key, buf);
    }
    template <class Int>
        requires std::is_integral_v<Int>
    json_object& add(std::string_view key, Int value) { return raw(key, std::to_string(value)); }

    /// A field whose value is already JSON text (an array, a nested object).
    json_object& raw(std::string_view key, std::string_view json) {
        text_ += text_.empty() ? "{" : ",";
        text_ += quote(key);
        text_ += ':';
        text_ += json;
        return *this;
    }
    std::string str() const { return text_.empty() ? "{}" : text_ + "}"; }

    static std::string quote(std::string_view s) {
        std::string out = "\"";
        for (char c : s) {
            if (c == '"' || c == '\\') {
                out += '\\';
                out += c;
            } else if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
            } else {
                out += c;
            }
        }
        return out + "\"";
    }

private:
    std::string text_;
};

using json_tree = boost::property_tree::ptree;

/// Parses one line of JSON; `where` names it in the error.
inline json_tree parse_json(const std::string& line, const std::string& where) {
    std::istringstream in(line);
    json_tree t;
    try {
        boost::property_tree::read_json(in, t);
    } catch (const boost::property_tree::json_parser_error& e) {
        throw input_error(where + ": not JSON: " + e.message());
    }
    return t;
}

/// The field `key` of `t` as a T; a missing or malformed field is named in the error.
template <class T> T json_field(const json_tree& t, const std::string& key, const std::string& where) {
    auto v = t.get_optional<std::string>(key);
    if (!v) throw input_error(where + ": field '" + key + "' is missing");
    if constexpr (std::is_same_v<T, std::string>) {
        return *v;
    } else {
        if (*v == "null") return T(-1);  // a non-finite number was written
        auto x = t.get_optional<T>(key);
        if (!x) throw input_error(where + ": field '" + key + "' is not a " + (std::is_same_v<T, bool> ? "boolean" : "number") + ": " + *v);
        return *x;
    }
}

} // namespace hybrid::bench
