// The activity heap (sat/heap.hpp) against a sorted reference.
#include <catch2/catch.hpp>

#include <hybrid/sat/heap.hpp>
#include <random>

// A namespace per file: the folder's tests build as one unit.
namespace heap_test {
using namespace hybrid::sat;

namespace {
/// Activities of 1..200 variables, all distinct.
std::vector<double> random_activities(std::mt19937_64& rng) {
    std::vector<double> activity(1 + rng() % 200);
    for (std::size_t v = 0; v < activity.size(); ++v) activity[v] = static_cast<double>(rng() % 1000) + v * 1e-6;
    return activity;
}
} // namespace

TEST_CASE("the heap pops variables by decreasing activity and follows increases", "[sat][heap]") {
    std::mt19937_64 rng(3);
    for (int round = 0; round < 50; ++round) {
        std::vector<double> activity = random_activities(rng);
        const int n = static_cast<int>(activity.size());
        var_heap heap;
        for (var v = 0; v < n; ++v) heap.insert(v, activity);
        REQUIRE(heap.valid(activity));
        for (int k = 0; k < n; ++k) {
            const var v = static_cast<var>(rng() % static_cast<unsigned>(n));
            activity[v] += static_cast<double>(rng() % 500);
            heap.increased(v, activity);
        }
        REQUIRE(heap.valid(activity));
        std::vector<bool> popped(n, false);
        double last = 1e300;
        for (int k = 0; k < n; ++k) {
            const var v = heap.pop(activity);
            REQUIRE_FALSE(popped[v]);
            popped[v] = true;
            REQUIRE(activity[v] <= last);
            last = activity[v];
            REQUIRE_FALSE(heap.contains(v));
            REQUIRE(heap.valid(activity));
            if (k % 7 == 0) { // re-insertion, as after backtracking
                heap.insert(v, activity);
                REQUIRE(heap.contains(v));
                REQUIRE(heap.pop(activity) == v); // it is again the maximum
            }
        }
        REQUIRE(heap.empty());
    }
}

TEST_CASE("appended variables come out as inserted ones, less those removed first", "[sat][heap]") {
    std::mt19937_64 rng(5);
    for (int round = 0; round < 50; ++round) {
        std::vector<double> activity = random_activities(rng);
        const int n = static_cast<int>(activity.size());
        std::vector<char> gone(n);
        for (auto& g : gone) g = rng() % 3 == 0;
        var_heap inserted, appended;
        for (var v = 0; v < n; ++v) {
            inserted.insert(v, activity);
            appended.append(v);
            REQUIRE(appended.contains(v));
        }
        REQUIRE(appended.size() == inserted.size());
        if (round % 2) { // removal before the order is restored, and after
            appended.remove_if([&](var v) { return gone[v] != 0; }, activity);
            inserted.remove_if([&](var v) { return gone[v] != 0; }, activity);
            REQUIRE(appended.valid(activity));
            REQUIRE(inserted.valid(activity));
        }
        const var v = static_cast<var>(rng() % static_cast<unsigned>(n));
        activity[v] += 300; // an increase restores the order first
        if (appended.contains(v)) appended.increased(v, activity);
        if (inserted.contains(v)) inserted.increased(v, activity);
        while (!inserted.empty()) {
            REQUIRE_FALSE(appended.empty());
            REQUIRE(appended.pop(activity) == inserted.pop(activity)); // distinct activities: one order
        }
        REQUIRE(appended.empty());
    }
}

} // namespace heap_test
