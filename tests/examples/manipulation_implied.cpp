// The manipulation domain's implied clauses (a held rod lies under the end effector
// that holds it): true in every state the actions reach on small tables, by brute
// force; the benchmark instances' plans are the same with and without them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include <hybrid/model/explore.hpp>

#include "manipulation/domain.hpp"
#include "manipulation/planners.hpp"
#include "manipulation/load.hpp"
#include "support/expected_plans.hpp"
#include "support/planning.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace manipulation_implied_test {
using namespace hybrid;
using manipulation::cell;

namespace {
/// A width × height table, both end effectors on its top row's ends, the given rods.
manipulation::instance table(int width, int height, std::vector<manipulation::rod> rods,
                             std::vector<cell> blocked = {}) {
    manipulation::instance in;
    in.name = "small";
    in.width = width;
    in.height = height;
    in.blocked = std::move(blocked);
    in.robots[0].ee = {0, height - 1};
    in.robots[1].ee = {width - 1, height - 1};
    in.rods = std::move(rods);
    in.horizon = 1;
    return in;
}
manipulation::rod rod_at(cell a, cell b) { return {{a, b}, {a, b}}; }
} // namespace

TEST_CASE("manipulation: the implied clauses hold in every reachable state of small tables") {
    const manipulation::instance tables[] = {
        table(4, 3, {rod_at({0, 0}, {1, 0})}),                         // 1 602 states, 414 with a rod held
        table(3, 3, {rod_at({1, 0}, {1, 1})}, {{2, 1}, {0, 1}}),       // a vertical rod, blocked cells
        table(4, 3, {rod_at({0, 0}, {0, 1}), rod_at({3, 0}, {3, 1})}), // two rods
    };
    for (const auto& in : tables) {
        const auto g = model::lower<manipulation::domain>(in);
        REQUIRE(!g.implied.empty());
        const auto broken = model::broken_implied(g, 1000); // far past the last new state
        INFO(broken.value_or(""));
        CHECK(!broken);
    }
}

TEST_CASE("manipulation: a clause the actions do not keep is found, with its distance from S0") {
    // "A held rod lies under the first robot's end effector": false once the second
    // robot grasps it, which it can two steps from S0 (move down, grasp) on this table.
    const auto in = table(2, 2, {rod_at({0, 0}, {1, 0})});
    auto g = model::lower<manipulation::domain>(in);
    const auto atom = [&](const std::string& name) {
        const auto it = std::find(g.atom_names.begin(), g.atom_names.end(), name);
        REQUIRE(it != g.atom_names.end());
        return static_cast<std::int32_t>(it - g.atom_names.begin());
    };
    g.implied.push_back({g.state(atom("holding(1,0)"), false), g.state(atom("ee(0)=0,0")), g.state(atom("ee(0)=1,0"))});
    const auto broken = model::broken_implied(g, 10);
    REQUIRE(broken);
    CHECK_THAT(*broken, Catch::Contains("holding(1,0)") && Catch::Contains("2 steps from S0"));
    CHECK(!model::broken_implied(g, 1)); // not within one step
}

TEST_CASE("manipulation: the plans are the same with and without the implied clauses") {
    for (const char* name : {"rm-01", "rm-02"}) // uncapped: every plan compared
        for (const char* spec : {"all=int", "all=pre"}) {
            const auto in =
                manipulation::load_instance(test_support::instance_file(std::string("manipulation/") + name + ".json"));
            CAPTURE(name, spec);
            auto with = test_support::run_spec<manipulation::domain>(in, spec, {.mode = mode::all});
            auto without =
                test_support::run_spec<manipulation::domain>(in, spec, {.mode = mode::all, .implied_clauses = false});
            std::sort(with.plans.begin(), with.plans.end());
            std::sort(without.plans.begin(), without.plans.end());
            CHECK(with.plans.size() == test_support::expected(name).at("plans").get<std::size_t>());
            CHECK(with.plans == without.plans);
            CHECK(with.invalid.empty());
        }
}

} // namespace manipulation_implied_test
