#include "legged/load.hpp"

#include <catch2/catch.hpp>

#include <string>

#include "load_support.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace legged_load_test {
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using nlohmann::json;

namespace {
// ll-03: legs [2,9] [4,7] [2,7] [0,7], CM [2,8], blocked includes [1,7] and [2,6].
json good() { return read_json(test_support::instance_file("legged/ll-03.json")); }
std::string error(const json& j) {
    return error_of([](const json& v) { return legged::parse_instance(v, "ll-03.json"); }, j);
}
} // namespace

TEST_CASE("legged loader: every shipped instance loads", "[examples][legged][load]") {
    const auto files = shipped_instance_files("legged");
    CHECK(files.size() >= 15);
    for (const auto& f : files) {
        INFO(f);
        CHECK_NOTHROW(legged::load_instance(f));
    }
}

TEST_CASE("legged loader: the loaded fields", "[examples][legged][load]") {
    const auto in = legged::parse_instance(good(), "ll-03.json");
    CHECK(in.name == "ll-03");
    CHECK(in.width == 10);
    CHECK(in.height == 10);
    CHECK(in.blocked.size() == 14);
    CHECK(in.is_blocked({1, 7}));
    CHECK_FALSE(in.is_blocked({0, 0}));
    CHECK(in.legs == std::array<legged::cell, 4>{{{2, 9}, {4, 7}, {2, 7}, {0, 7}}});
    CHECK(in.cm == legged::cell{2, 8});
    CHECK(in.goal == legged::cell{5, 6});
    CHECK(in.horizon == 9);
    CHECK(in.geo.body_height == 1.5);
    CHECK(in.geo.leg_length == 3.0);
    CHECK(in.index({3, 4}) == 34);
    CHECK(in.cell_at(34) == legged::cell{3, 4});
}

TEST_CASE("legged loader: optional fields: name defaults to the file stem, geometry to the defaults",
          "[examples][legged][load]") {
    json j = good();
    j.erase("name");
    CHECK(legged::parse_instance(j, "dir/some-name.json").name == "some-name");
    j["geometry"] = {{"leg_length", 3.5}};
    auto in = legged::parse_instance(j, "x.json");
    CHECK(in.geo.leg_length == 3.5);
    CHECK(in.geo.body_height == 1.5);
    j["geometry"] = json::object();
    CHECK(legged::parse_instance(j, "x.json").geo.leg_length == 3.0);
    // The goal may be blocked: the CM may stand above a blocked cell.
    j["goal"] = {2, 6};
    CHECK(error(j) == "");
}

TEST_CASE("legged loader: unknown and missing fields", "[examples][legged][load]") {
    json j = good();
    j["colour"] = "red";
    CHECK(error(j) == "ll-03.json: colour: unknown field");
    for (const char* key : {"domain", "width", "height", "blocked", "legs", "cm", "goal", "horizon"}) {
        json m = good();
        m.erase(key);
        CHECK(error(m) == std::string("ll-03.json: ") + key + ": missing required field");
    }
    j = good();
    j["geometry"] = {{"leg_length", 3.0}, {"gravity", 9.81}};
    CHECK(error(j) == "ll-03.json: geometry.gravity: unknown field");
    CHECK(error(json::array()) == "ll-03.json: (top level): expected an object, got array");
}

TEST_CASE("legged loader: wrong types and non-integers", "[examples][legged][load]") {
    json j = good();
    j["width"] = "10";
    CHECK(error(j) == "ll-03.json: width: expected an integer, got string");
    j = good();
    j["horizon"] = 9.5;
    CHECK(error(j) == "ll-03.json: horizon: expected an integer, got non-integer number 9.5");
    j = good();
    j["horizon"] = 9.0;
    CHECK_THAT(error(j), StartsWith("ll-03.json: horizon: expected an integer"));
    j = good();
    j["cm"] = {2.5, 8};
    CHECK(error(j) == "ll-03.json: cm[0]: expected an integer, got non-integer number 2.5");
    j = good();
    j["cm"] = {2, 8, 0};
    CHECK(error(j) == "ll-03.json: cm: expected a cell [x, y], got [2,8,0]");
    j = good();
    j["blocked"][3] = "here";
    CHECK(error(j) == "ll-03.json: blocked[3]: expected a cell [x, y], got string");
    j = good();
    j["blocked"] = {{"x", 1}};
    CHECK_THAT(error(j), StartsWith("ll-03.json: blocked"));
    j = good();
    j["legs"] = json::object();
    CHECK(error(j) == "ll-03.json: legs: expected an array, got object");
    j = good();
    j["name"] = 3;
    CHECK(error(j) == "ll-03.json: name: expected a string, got number");
    j = good();
    j["domain"] = "manipulation";
    CHECK(error(j) == "ll-03.json: domain: expected \"legged\", got \"manipulation\"");
    j = good();
    j["geometry"] = {{"body_height", "high"}};
    CHECK(error(j) == "ll-03.json: geometry.body_height: expected a number, got string");
    j = good();
    j["geometry"] = {{"leg_length", -1}};
    CHECK(error(j) == "ll-03.json: geometry.leg_length: must be positive");
    j = good();
    j["geometry"] = 3;
    CHECK(error(j) == "ll-03.json: geometry: expected an object, got number");
    j = good();
    j["width"] = 1e30;
    CHECK_THAT(error(j), StartsWith("ll-03.json: width: expected an integer"));
    j = good();
    j["width"] = 123456789012345LL;
    CHECK(error(j) == "ll-03.json: width: integer 123456789012345 is out of range");
}

TEST_CASE("legged loader: grid size and horizon", "[examples][legged][load]") {
    json j = good();
    j["width"] = 0;
    CHECK(error(j) == "ll-03.json: width: 0 is not in [1, 1000]");
    j = good();
    j["height"] = -2;
    CHECK(error(j) == "ll-03.json: height: -2 is not in [1, 1000]");
    j = good();
    j["horizon"] = -1;
    CHECK(error(j) == "ll-03.json: horizon: -1 is negative");
    j = good();
    j["horizon"] = 0;
    CHECK(error(j) == "");
}

TEST_CASE("legged loader: cells outside the grid", "[examples][legged][load]") {
    json j = good();
    j["legs"][1] = {10, 7};
    CHECK(error(j) == "ll-03.json: legs[1]: cell [10, 7] is outside the 10x10 grid");
    j = good();
    j["goal"] = {0, 10};
    CHECK(error(j) == "ll-03.json: goal: cell [0, 10] is outside the 10x10 grid");
    j = good();
    j["cm"] = {-1, 8};
    CHECK(error(j) == "ll-03.json: cm: cell [-1, 8] is outside the 10x10 grid");
    j = good();
    j["blocked"].push_back({3, 12});
    CHECK(error(j) == "ll-03.json: blocked[14]: cell [3, 12] is outside the 10x10 grid");
}

TEST_CASE("legged loader: legs: count, blocked cells, shared cells", "[examples][legged][load]") {
    json j = good();
    j["legs"].erase(3);
    CHECK(error(j) == "ll-03.json: legs: expected 4 elements, got 3");
    j = good();
    j["legs"].push_back({1, 1});
    CHECK(error(j) == "ll-03.json: legs: expected 4 elements, got 5");
    j = good();
    j["legs"][2] = {1, 7};
    CHECK(error(j) == "ll-03.json: legs[2]: cell [1, 7] is blocked");
    j = good();
    j["legs"][3] = {2, 9};
    CHECK(error(j) == "ll-03.json: legs[3]: cell [2, 9] already holds legs[0]");
}

TEST_CASE("legged loader: an initial state failing a check", "[examples][legged][load]") {
    json j = good();
    j["legs"][1] = {5, 7}; // dx = 3, dy = 1 from the CM: out of reach
    CHECK(error(j) ==
          "ll-03.json: legs[1]: initial state fails L_leg: cell [5, 7] is out of reach of the CM at [2, 8]");
    j = good();
    j["cm"] = {2, 7}; // on the hull's edge from [0, 7] to [4, 7]
    CHECK(error(j) ==
          "ll-03.json: cm: initial state fails L_bal: [2, 7] is not strictly inside the support polygon of the legs");
    j = good();
    j["geometry"] = {{"leg_length", 2.0}};
    CHECK_THAT(error(j), StartsWith("ll-03.json: legs[1]: initial state fails L_leg"));
}

TEST_CASE("legged loader: files: invalid JSON and missing files name the file", "[examples][legged][load]") {
    const temp_file bad("hybrid-legged-bad.json", "{\"domain\": \"legged\",\n \"width\": 10,,\n}");
    try {
        legged::load_instance(bad.path);
        FAIL("no error");
    } catch (const hybrid::input_error& e) {
        CHECK_THAT(e.what(), StartsWith(bad.path + ": invalid JSON: "));
        CHECK_THAT(e.what(), Contains("line 2"));
    }
    const temp_file empty("hybrid-legged-empty.json", "");
    CHECK_THROWS_WITH(legged::load_instance(empty.path), StartsWith(empty.path + ": invalid JSON: "));
    CHECK_THROWS_WITH(legged::load_instance("/nonexistent/ll-99.json"), "/nonexistent/ll-99.json: cannot open file");
    const temp_file wrong("hybrid-legged-wrong.json", "{\"domain\": \"legged\"}");
    CHECK_THROWS_WITH(legged::load_instance(wrong.path), wrong.path + ": width: missing required field");
}

} // namespace legged_load_test
