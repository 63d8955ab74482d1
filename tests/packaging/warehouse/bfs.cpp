// warehouse-bfs FILE: the number of feasible plans at the instance's horizon, by
// breadth-first search over the ground problem (model/explore.hpp), every
// check evaluated on every state: the independent count the strategies must match.
#include <iostream>

#include <hybrid/model/evaluate.hpp>
#include <hybrid/model/explore.hpp>

#include "load.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: warehouse-bfs FILE\n";
        return 1;
    }
    const warehouse::instance in = warehouse::load_instance(argv[1]);
    const auto g = hybrid::model::lower<warehouse::domain>(in);
    const auto feasible = [&](const hybrid::model::state& s) {
        std::vector<int> v;
        for (const auto& c : g.checks) {
            if (!hybrid::model::applies(c, s)) continue;
            hybrid::model::read_inputs(c, s, v);
            if (!hybrid::model::evaluate_check<warehouse::domain>(in, c.kind, c.object, v)) return false;
        }
        return true;
    };
    std::cout << hybrid::model::count_plans(g, in.horizon, feasible) << ' ' << hybrid::model::count_plans(g, in.horizon)
              << '\n';
    return 0;
}
