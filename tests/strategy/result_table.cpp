// strategy/result_table.hpp: the flat array and the open-addressing table give the
// answers a std::map gives, for random keys over small and large input spaces, also
// after a switch to the flat array in the middle.
#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <random>

#include <hybrid/strategy/result_table.hpp>

// A namespace per file: the folder's tests build as one unit.
namespace result_table_test {
using hybrid::strategy::result_table;

namespace {
/// Inserts and looks up `steps` random keys below `space` in t and in a std::map; at step
/// `densify_at`, t switches to its flat array.
void agrees_with_map(std::uint64_t space, int steps, int densify_at, std::uint64_t seed) {
    result_table t(space);
    std::map<std::uint64_t, bool> truth;
    std::mt19937_64 rng(seed);
    for (int i = 0; i < steps; ++i) {
        if (i == densify_at) t.make_dense();
        const std::uint64_t key = rng() % space;
        const bool passes = (rng() & 1) != 0;
        const auto known = truth.find(key);
        REQUIRE(t.find(key) == (known == truth.end() ? -1 : known->second ? 1 : 0));
        REQUIRE(t.insert(key, passes) == (known == truth.end()));
        truth.emplace(key, passes);
        REQUIRE(t.find(key) == (truth.at(key) ? 1 : 0));
        REQUIRE(t.size() == truth.size());
    }
    for (const auto& [key, passes] : truth) REQUIRE(t.find(key) == (passes ? 1 : 0));
}
} // namespace

TEST_CASE("result_table: a small input space, flat from the start") {
    agrees_with_map(1000, 5000, -1, 1);
    agrees_with_map(1, 10, -1, 2);
}

TEST_CASE("result_table: a large input space, open addressing through several growths") {
    agrees_with_map(std::uint64_t{1} << 40, 20000, -1, 3);
    agrees_with_map(UINT64_MAX, 20000, -1, 7);                    // the largest space the cache indexes
    agrees_with_map(result_table::dense_limit + 1, 20000, -1, 4); // keys collide often
}

TEST_CASE("result_table: the switch to the flat array keeps what is recorded") {
    agrees_with_map(result_table::dense_limit * 2, 20000, 10000, 5);
    agrees_with_map(result_table::dense_limit * 2, 100, 0, 6);
}

TEST_CASE("result_table: an empty table knows nothing") {
    const result_table small(10), large(std::uint64_t{1} << 50);
    CHECK(small.find(3) == -1);
    CHECK(large.find(std::uint64_t{1} << 49) == -1);
    CHECK(small.size() == 0);
}

} // namespace result_table_test
