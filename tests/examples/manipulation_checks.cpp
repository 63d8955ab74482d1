#include "manipulation/checks.hpp"

#include <catch2/catch.hpp>

#include <string>

#include "truth_table.hpp"
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace manipulation_checks_test {
using manipulation::cell;

namespace {
manipulation::instance rm01() {
    return manipulation::load_instance(test_support::instance_file("manipulation/rm-01.json"));
}
} // namespace

TEST_CASE("L_rob and L_pay equal the reference tables of rm-01, per input", "[examples][manipulation]") {
    const auto in = rm01();
    REQUIRE(in.cells() == 121);
    for (const auto& [file, check] : {std::pair{"rob_rm-01.txt", &manipulation::robots_clear},
                                      std::pair{"pay_rm-01.txt", &manipulation::payload_clear}}) {
        const auto rows = read_truth_table(file);
        REQUIRE(rows.size() == 14641);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const auto& r = rows[i];
            const cell a{r.cells[0], r.cells[1]}, b{r.cells[2], r.cells[3]};
            REQUIRE(i == std::size_t(in.index(a) * in.cells() + in.index(b))); // table order is index order
            if (check(in, a, b) != (r.value == 1)) {
                ++mismatches;
                UNSCOPED_INFO(file << " line " << i + 1);
            }
        }
        CHECK(mismatches == 0);
    }
}

TEST_CASE("the batch tables equal the per-input checks and the reference tables", "[examples][manipulation]") {
    const auto in = rm01();
    const auto tables = manipulation::precompute_tables(in);
    const auto rob = read_truth_table("rob_rm-01.txt");
    const auto pay = read_truth_table("pay_rm-01.txt");
    REQUIRE(tables.rob.size() == rob.size());
    REQUIRE(tables.pay.size() == pay.size());
    std::size_t mismatches = 0;
    for (int i = 0; i < in.cells(); ++i)
        for (int k = 0; k < in.cells(); ++k) {
            const std::size_t at = std::size_t(i) * in.cells() + k;
            const cell a = in.cell_at(i), b = in.cell_at(k);
            mismatches += tables.rob[at] != manipulation::robots_clear(in, a, b);
            mismatches += tables.pay[at] != manipulation::payload_clear(in, a, b);
            mismatches += tables.rob[at] != rob[at].value;
            mismatches += tables.pay[at] != pay[at].value;
        }
    CHECK(mismatches == 0);
}

TEST_CASE("batch equals per-input on every shipped manipulation instance", "[examples][manipulation]") {
    for (const std::string& file :
         {test_support::instance_file("manipulation/rm-02.json"),
          test_support::instance_file("manipulation/rm-03.json"),
          test_support::instance_file("manipulation/rm-04.json"),
          test_support::instance_file("manipulation/rm-05.json"), test_support::reference_file("tiny/tm-01.json"),
          test_support::reference_file("tiny/tm-03.json"), test_support::reference_file("tiny/tm-05.json")}) {
        INFO(file);
        const auto in = manipulation::load_instance(file);
        const auto tables = manipulation::precompute_tables(in);
        std::size_t mismatches = 0;
        for (int i = 0; i < in.cells(); ++i)
            for (int k = 0; k < in.cells(); ++k) {
                const std::size_t at = std::size_t(i) * in.cells() + k;
                mismatches += tables.rob[at] != manipulation::robots_clear(in, in.cell_at(i), in.cell_at(k));
                mismatches += tables.pay[at] != manipulation::payload_clear(in, in.cell_at(i), in.cell_at(k));
            }
        CHECK(mismatches == 0);
    }
}

TEST_CASE("the checks' precompute hooks equal feasible on every input", "[examples][manipulation]") {
    using manipulation::payload_check, manipulation::robots_check;
    for (const std::string& file :
         {test_support::instance_file("manipulation/rm-01.json"),
          test_support::instance_file("manipulation/rm-03.json"),
          test_support::instance_file("manipulation/rm-05.json"), test_support::reference_file("tiny/tm-01.json"),
          test_support::reference_file("tiny/tm-05.json")}) {
        INFO(file);
        const auto in = manipulation::load_instance(file);
        const int n = in.cells();
        std::size_t mismatches = 0;
        const auto rob = robots_check::precompute(in, 0);
        REQUIRE(rob.size() == std::size_t(n) * n);
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < n; ++k) {
                const int v[] = {i, k};
                mismatches += rob[std::size_t(i) * n + k] != robots_check::feasible(in, 0, v);
            }
        REQUIRE(!in.rods.empty());
        for (int o = 0; o < static_cast<int>(in.rods.size()); ++o) {
            const auto pay = payload_check::precompute(in, o);
            REQUIRE(pay.size() == std::size_t(n));
            std::size_t failing = 0;
            for (int i = 0; i < n; ++i) {
                const int v[] = {i};
                mismatches += pay[i] != payload_check::feasible(in, o, v);
                failing += pay[i] == 0;
            }
            CHECK(failing > 0); // rods near the edge leave the grid: the table has zeros to get right
        }
        CHECK(mismatches == 0);
    }
}

TEST_CASE("cell points and indices", "[examples][manipulation]") {
    const auto in = rm01();
    CHECK(in.point({3, 7}).isApprox(Eigen::Vector3d(0.3, 0.7, 0.05)));
    CHECK(in.index({0, 0}) == 0);
    CHECK(in.index({0, 1}) == 1);
    CHECK(in.index({1, 0}) == 11);
    for (int i = 0; i < in.cells(); ++i) CHECK(in.index(in.cell_at(i)) == i);
}

TEST_CASE("L_pay and L_rob on hand-made cases", "[examples][manipulation]") {
    auto in = rm01();
    // An obstacle lying on the table along y under x = 0.25: the rod from (0.2, 0.5) to
    // (0.3, 0.5) at height 0.05 passes 0.05 above its axis.
    in.obstacles = {{Eigen::Vector3d(0.25, 0.0, 0.0), Eigen::Vector3d(0.25, 1.0, 0.0), 0.01}};
    CHECK(manipulation::payload_clear(in, {2, 5}, {3, 5})); // 0.05 > 0.02 + 0.01
    in.obstacles[0].radius = 0.04;
    CHECK_FALSE(manipulation::payload_clear(in, {2, 5}, {3, 5})); // 0.05 <= 0.02 + 0.04
    CHECK(manipulation::payload_clear(in, {5, 5}, {6, 5}));       // far along x
    in.obstacles.clear();
    CHECK(manipulation::payload_clear(in, {2, 5}, {3, 5}));
    // Both arms reaching the same cell collide; far-apart cells near each shoulder do not.
    CHECK_FALSE(manipulation::robots_clear(in, {5, 5}, {5, 5}));
    CHECK(manipulation::robots_clear(in, {1, 5}, {9, 5}));
    // A cell beyond the reach of robot 0 (1.6 m) fails whatever robot 1 does.
    in.robots[0].shoulder = Eigen::Vector3d(-1.0, 0.5, 0.35);
    CHECK_FALSE(manipulation::robots_clear(in, {10, 5}, {9, 0}));
}

} // namespace manipulation_checks_test
