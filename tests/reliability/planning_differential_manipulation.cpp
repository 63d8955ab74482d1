// Every strategy spec of the manipulation domain against breadth-first enumeration, on
// random 4x4 and 5x4 instances (planning_differential.hpp).
#include "manipulation/domain.hpp"
#include "manipulation/planners.hpp"
#include "manipulation/load.hpp"

#include "reliability/planning_differential.hpp"

// A namespace per file: the folder's tests build as one unit.
namespace planning_differential_manipulation_test {
TEST_CASE("manipulation: all 64 strategy specs give the enumerated plans on random tiny instances",
          "[reliability][plan]") {
    using reliability::random_cell;
    reliability::every_spec_agrees_with_enumeration<manipulation::domain>(
        11, 6,
        [](std::mt19937_64& rng) {
            const int width = 4 + static_cast<int>(rng() % 2), height = 4;
            nlohmann::json blocked = nlohmann::json::array(), obstacles = nlohmann::json::array();
            for (int i = static_cast<int>(rng() % 2); i > 0; --i) blocked.push_back(random_cell(rng, width, height));
            // A rod on two neighbouring cells, its goal one translation away.
            const int x = static_cast<int>(rng() % (width - 1)), y = static_cast<int>(rng() % (height - 1));
            const bool across = rng() % 2;
            const int dx = static_cast<int>(rng() % 3) - 1, dy = static_cast<int>(rng() % 3) - 1;
            const nlohmann::json cells = {{x, y}, {x + across, y + !across}};
            const nlohmann::json goal = {{x + dx, y + dy}, {x + across + dx, y + !across + dy}};
            if (rng() % 2)
                obstacles.push_back({{"p", {0.05 * (rng() % 8), 0.05 * (rng() % 8), 0.0}},
                                     {"q", {0.05 * (rng() % 8), 0.05 * (rng() % 8), 0.3}},
                                     {"radius", 0.02}});
            return nlohmann::json{{"domain", "manipulation"},
                                  {"width", width},
                                  {"height", height},
                                  {"blocked", blocked},
                                  {"robots",
                                   {{{"shoulder", {-0.3, 0.15, 0.35}}, {"ee", random_cell(rng, width, height)}},
                                    {{"shoulder", {0.7, 0.15, 0.35}}, {"ee", random_cell(rng, width, height)}}}},
                                  {"rods", {{{"cells", cells}, {"goal", goal}}}},
                                  {"obstacles", obstacles},
                                  {"horizon", 2 + static_cast<int>(rng() % 3)}};
        },
        manipulation::parse_instance);
}

} // namespace planning_differential_manipulation_test
