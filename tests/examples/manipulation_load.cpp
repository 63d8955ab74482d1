#include "manipulation/load.hpp"

#include <catch2/catch.hpp>

#include <string>

#include "load_support.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace manipulation_load_test {
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using nlohmann::json;

namespace {
// rm-01: 11x11, blocked [1,9] [10,10]; end effectors [5,8] and [8,8];
// one rod on [7,9] [7,10] with goal [4,9] [4,10]; three obstacles.
json good() { return read_json(test_support::instance_file("manipulation/rm-01.json")); }
std::string error(const json& j) {
    return error_of([](const json& v) { return manipulation::parse_instance(v, "rm-01.json"); }, j);
}
} // namespace

TEST_CASE("manipulation loader: every shipped instance loads", "[examples][manipulation][load]") {
    const auto files = shipped_instance_files("manipulation");
    CHECK(files.size() >= 13);
    for (const auto& f : files) {
        INFO(f);
        CHECK_NOTHROW(manipulation::load_instance(f));
    }
}

TEST_CASE("manipulation loader: the loaded fields", "[examples][manipulation][load]") {
    const auto in = manipulation::parse_instance(good(), "rm-01.json");
    CHECK(in.name == "rm-01");
    CHECK(in.width == 11);
    CHECK(in.height == 11);
    CHECK(in.is_blocked({10, 10}));
    CHECK(in.robots[0].shoulder == Eigen::Vector3d(-0.3, 0.5, 0.35));
    CHECK(in.robots[1].ee == manipulation::cell{8, 8});
    REQUIRE(in.rods.size() == 1);
    CHECK(in.rods[0].cells == std::array<manipulation::cell, 2>{{{7, 9}, {7, 10}}});
    CHECK(in.rods[0].goal == std::array<manipulation::cell, 2>{{{4, 9}, {4, 10}}});
    REQUIRE(in.obstacles.size() == 3);
    CHECK(in.obstacles[2].radius == 0.019);
    CHECK(in.horizon == 13);
    CHECK(in.geo.cell == 0.1);
    CHECK(in.geo.upper_arm == 0.8);
}

TEST_CASE("manipulation loader: optional fields", "[examples][manipulation][load]") {
    json j = good();
    j.erase("name");
    CHECK(manipulation::parse_instance(j, "a/b/rm-x.json").name == "rm-x");
    j["geometry"] = {{"rod_radius", 0.01}};
    const auto in = manipulation::parse_instance(j, "rm-01.json");
    CHECK(in.geo.rod_radius == 0.01);
    CHECK(in.geo.link_radius == 0.04);
    j["rods"] = json::array();
    j["obstacles"] = json::array();
    j["blocked"] = json::array();
    CHECK(error(j) == "");
}

TEST_CASE("manipulation loader: unknown and missing fields", "[examples][manipulation][load]") {
    json j = good();
    j["legs"] = json::array();
    CHECK(error(j) == "rm-01.json: legs: unknown field");
    for (const char* key : {"domain", "width", "height", "blocked", "robots", "rods", "obstacles", "horizon"}) {
        json m = good();
        m.erase(key);
        CHECK(error(m) == std::string("rm-01.json: ") + key + ": missing required field");
    }
    j = good();
    j["robots"][0]["arm"] = 1;
    CHECK(error(j) == "rm-01.json: robots[0].arm: unknown field");
    j = good();
    j["robots"][1].erase("shoulder");
    CHECK(error(j) == "rm-01.json: robots[1].shoulder: missing required field");
    j = good();
    j["rods"][0]["colour"] = "red";
    CHECK(error(j) == "rm-01.json: rods[0].colour: unknown field");
    j = good();
    j["rods"][0].erase("goal");
    CHECK(error(j) == "rm-01.json: rods[0].goal: missing required field");
    j = good();
    j["obstacles"][1].erase("radius");
    CHECK(error(j) == "rm-01.json: obstacles[1].radius: missing required field");
    j = good();
    j["geometry"] = {{"cell", 0.1}, {"wrist", 0.2}};
    CHECK(error(j) == "rm-01.json: geometry.wrist: unknown field");
}

TEST_CASE("manipulation loader: wrong types and values", "[examples][manipulation][load]") {
    json j = good();
    j["height"] = 11.5;
    CHECK(error(j) == "rm-01.json: height: expected an integer, got non-integer number 11.5");
    j = good();
    j["robots"][0]["shoulder"] = {0.1, 0.2};
    CHECK(error(j) == "rm-01.json: robots[0].shoulder: expected 3 elements, got 2");
    j = good();
    j["robots"][0]["shoulder"][2] = "up";
    CHECK(error(j) == "rm-01.json: robots[0].shoulder[2]: expected a number, got string");
    j = good();
    j["robots"][0]["ee"] = {5, 8.5};
    CHECK(error(j) == "rm-01.json: robots[0].ee[1]: expected an integer, got non-integer number 8.5");
    j = good();
    j["obstacles"][0]["radius"] = -0.1;
    CHECK(error(j) == "rm-01.json: obstacles[0].radius: must not be negative");
    j = good();
    j["geometry"] = {{"upper_arm", 0}};
    CHECK(error(j) == "rm-01.json: geometry.upper_arm: must be positive");
    j = good();
    j["geometry"] = {{"link_radius", "thin"}};
    CHECK(error(j) == "rm-01.json: geometry.link_radius: expected a number, got string");
    j = good();
    j["domain"] = "legged";
    CHECK(error(j) == "rm-01.json: domain: expected \"manipulation\", got \"legged\"");
    j = good();
    j["horizon"] = -3;
    CHECK(error(j) == "rm-01.json: horizon: -3 is negative");
    j = good();
    j["width"] = 0;
    CHECK(error(j) == "rm-01.json: width: 0 is not in [1, 1000]");
    j = good();
    j["rods"] = {{"cells", 1}};
    CHECK_THAT(error(j), StartsWith("rm-01.json: rods"));
}

TEST_CASE("manipulation loader: robots: count, cells", "[examples][manipulation][load]") {
    json j = good();
    j["robots"].push_back(j["robots"][0]);
    CHECK(error(j) == "rm-01.json: robots: expected 2 elements, got 3");
    j = good();
    j["robots"].erase(1);
    CHECK(error(j) == "rm-01.json: robots: expected 2 elements, got 1");
    j = good();
    j["robots"][0]["ee"] = {11, 0};
    CHECK(error(j) == "rm-01.json: robots[0].ee: cell [11, 0] is outside the 11x11 grid");
    j = good();
    j["robots"][1]["ee"] = {1, 9};
    CHECK(error(j) == "rm-01.json: robots[1].ee: cell [1, 9] is blocked");
    j = good();
    j["robots"][1]["ee"] = {5, 8};
    CHECK(error(j) == "rm-01.json: robots[1].ee: cell [5, 8] already holds robots[0]'s end effector");
    // An end effector may stand over a rod.
    j = good();
    j["robots"][1]["ee"] = {7, 9};
    CHECK(error(j) == "");
}

TEST_CASE("manipulation loader: rods: cells, neighbours, overlap, goal", "[examples][manipulation][load]") {
    json j = good();
    j["rods"][0]["cells"] = {{10, 9}, {10, 10}};
    j["rods"][0]["goal"] = {{9, 9}, {9, 10}};
    CHECK(error(j) == "rm-01.json: rods[0].cells[1]: cell [10, 10] is blocked");
    j = good();
    j["rods"][0]["cells"] = {{7, 10}, {7, 11}};
    CHECK(error(j) == "rm-01.json: rods[0].cells[1]: cell [7, 11] is outside the 11x11 grid");
    j = good();
    j["rods"][0]["cells"] = {{7, 8}, {7, 10}};
    j["rods"][0]["goal"] = {{4, 8}, {4, 10}};
    CHECK(error(j) == "rm-01.json: rods[0].cells: cells [7, 8] and [7, 10] are not 4-neighbours");
    j = good();
    j["rods"][0]["cells"] = {{7, 9}, {8, 10}};
    j["rods"][0]["goal"] = {{4, 9}, {5, 10}};
    CHECK(error(j) == "rm-01.json: rods[0].cells: cells [7, 9] and [8, 10] are not 4-neighbours");
    j = good();
    j["rods"][0]["cells"] = {{7, 9}, {7, 9}};
    j["rods"][0]["goal"] = {{4, 9}, {4, 9}};
    CHECK(error(j) == "rm-01.json: rods[0].cells: cells [7, 9] and [7, 9] are not 4-neighbours");
    j = good();
    j["rods"][0]["goal"] = {{4, 9}, {5, 9}};
    CHECK_THAT(error(j), StartsWith("rm-01.json: rods[0].goal: not a translation of cells"));
    j = good();
    j["rods"][0]["goal"] = {{4, 10}, {4, 9}}; // swapped ends: a rotation, not a translation
    CHECK_THAT(error(j), StartsWith("rm-01.json: rods[0].goal: not a translation of cells"));
    j = good();
    j["rods"][0]["goal"] = {{4, 10}, {4, 11}};
    CHECK(error(j) == "rm-01.json: rods[0].goal[1]: cell [4, 11] is outside the 11x11 grid");
    j = good();
    j["rods"][0]["goal"] = {{1, 8}, {1, 9}};
    CHECK(error(j) == "rm-01.json: rods[0].goal[1]: cell [1, 9] is blocked");
    j = good();
    j["rods"][0]["goal"] = {{2}, {3}};
    CHECK(error(j) == "rm-01.json: rods[0].goal[0]: expected a cell [x, y], got [2]");
    j = good();
    j["rods"].push_back({{"cells", {{7, 8}, {7, 9}}}, {"goal", {{3, 8}, {3, 9}}}});
    CHECK(error(j) == "rm-01.json: rods[1].cells: cell [7, 9] is also covered by rods[0]");
    j = good();
    j["rods"].push_back({{"cells", {{2, 2}, {3, 2}}}, {"goal", {{2, 3}, {3, 3}}}});
    CHECK(error(j) == "");
}

TEST_CASE("manipulation loader: an initial state failing a check", "[examples][manipulation][load]") {
    json j = good();
    j["robots"][0]["shoulder"] = {-5.0, 0.5, 0.35};
    CHECK(error(j) == "rm-01.json: robots[0].ee: initial state fails L_rob: cell [5, 8] is out of the arm's reach");
    // Both end effectors reachable, the arms colliding: find such a pair of free cells.
    const auto in = manipulation::parse_instance(good(), "rm-01.json");
    bool found = false;
    for (int a = 0; a < in.cells() && !found; ++a)
        for (int b = 0; b < in.cells() && !found; ++b) {
            const auto ca = in.cell_at(a), cb = in.cell_at(b);
            if (a == b || in.is_blocked(ca) || in.is_blocked(cb) || !manipulation::reach(in, 0, ca) ||
                !manipulation::reach(in, 1, cb) || manipulation::robots_clear(in, ca, cb))
                continue;
            found = true;
            j = good();
            j["robots"][0]["ee"] = {ca.x, ca.y};
            j["robots"][1]["ee"] = {cb.x, cb.y};
            CHECK(error(j) == "rm-01.json: robots: initial state fails L_rob: the arms collide with end effectors at " +
                                  strict_json::cell_text(ca) + " and " + strict_json::cell_text(cb));
        }
    CHECK(found);
    j = good();
    j["obstacles"].push_back({{"p", {0.7, 0.95, 0.0}}, {"q", {0.7, 0.95, 0.3}}, {"radius", 0.01}});
    CHECK(error(j) == "rm-01.json: rods[0].cells: initial state fails L_pay: the rod collides with obstacles[3]");
}

TEST_CASE("manipulation loader: files: invalid JSON and missing files name the file",
          "[examples][manipulation][load]") {
    const temp_file bad("hybrid-manipulation-bad.json", "{\"domain\": \"manipulation\"\n\n  \"width\": 11}");
    try {
        manipulation::load_instance(bad.path);
        FAIL("no error");
    } catch (const hybrid::input_error& e) {
        CHECK_THAT(e.what(), StartsWith(bad.path + ": invalid JSON: "));
        CHECK_THAT(e.what(), Contains("line 3"));
    }
    CHECK_THROWS_WITH(manipulation::load_instance("/nonexistent/rm-99.json"),
                      "/nonexistent/rm-99.json: cannot open file");
}

} // namespace manipulation_load_test
