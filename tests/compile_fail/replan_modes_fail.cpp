// expect: all Replan policies of one planner must use the same replan_mode
#include "mini_domain.hpp"
int main() {
    return static_cast<int>(
        hybrid::planner<mini::domain, hybrid::Replan<mini::first_check>,
                        hybrid::Replan<mini::second_check, hybrid::replan_mode::incremental>>::strategies()
            .kinds.size());
}
