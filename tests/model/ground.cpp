// model/ground.hpp: a ground check's canonical key, computed without changing the
// values, is the key of what canonicalize leaves, on every input of checks whose
// conditional inputs depend on other inputs, in chains too.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include <hybrid/model/ground.hpp>

// A namespace per file: the folder's tests build as one unit.
namespace ground_test {
using namespace hybrid::model;

namespace {
/// The key of values (first input slowest).
std::uint64_t key_of(const ground_check& gc, const std::vector<int>& values) {
    std::uint64_t k = 0;
    for (std::size_t i = 0; i < values.size(); ++i) k = k * gc.inputs[i].domain() + values[i];
    return k;
}

/// Calls f on every value tuple of gc's input space.
template <class F> void for_each_input(const ground_check& gc, F&& f) {
    std::vector<int> values(gc.inputs.size(), 0);
    for (;;) {
        f(values);
        std::size_t i = values.size();
        while (i-- > 0) {
            if (++values[i] < gc.inputs[i].domain()) break;
            values[i] = 0;
        }
        if (i == static_cast<std::size_t>(-1)) return;
    }
}
} // namespace

TEST_CASE("ground_check: canonical_key is the key of the canonical form") {
    // Inputs: 0 boolean, 1 boolean when 0, 2 a group of 3 when 1 (a chain), 3 a group
    // of 4 when 0, 4 a group of 2 always.
    ground_check gc;
    gc.inputs = {{0, 0, -1}, {1, 0, 0}, {2, 3, 1}, {5, 4, 0}, {9, 2, -1}};
    std::uint64_t inputs = 0, canonical = 0;
    for_each_input(gc, [&](const std::vector<int>& values) {
        std::vector<int> expected = values;
        gc.canonicalize(expected);
        CAPTURE(values);
        CHECK(gc.canonical_key(values) == key_of(gc, expected));
        ++inputs;
        canonical += expected == values;
    });
    CHECK(inputs == 2 * 2 * 3 * 4 * 2);
    // Canonical: input 0 is 0 (then 1, 2, 3 are 0) or 1 with input 1 0 (then 2 is 0) or 1.
    CHECK(canonical == 2 * (1 + 4 * (1 + 3)));
}

} // namespace ground_test
