// Every strategy spec of the legged domain against breadth-first enumeration, on random
// 4x4 and 5x4 instances (planning_differential.hpp): four of them, since each of the
// eight specs with Pre on balance precomputes its million inputs on each.
#include "legged/domain.hpp"
#include "legged/planners.hpp"
#include "legged/load.hpp"

#include "reliability/planning_differential.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace planning_differential_legged_test {
TEST_CASE("legged: all 64 strategy specs give the enumerated plans on random tiny instances", "[reliability][plan]") {
    reliability::every_spec_agrees_with_enumeration<legged::domain>(
        7, 4,
        [](std::mt19937_64& rng) {
            const int width = 4 + static_cast<int>(rng() % 2), height = 4;
            nlohmann::json blocked = nlohmann::json::array(), legs = nlohmann::json::array();
            for (int i = static_cast<int>(rng() % 3); i > 0; --i)
                blocked.push_back(reliability::random_cell(rng, width, height));
            for (int i = 0; i < 4; ++i) legs.push_back(reliability::random_cell(rng, width, height));
            return nlohmann::json{{"domain", "legged"},
                                  {"width", width},
                                  {"height", height},
                                  {"blocked", blocked},
                                  {"legs", legs},
                                  {"cm", reliability::random_cell(rng, width, height)},
                                  {"goal", reliability::random_cell(rng, width, height)},
                                  {"horizon", 1 + static_cast<int>(rng() % 3)}};
        },
        legged::parse_instance);
}

} // namespace planning_differential_legged_test
