// A twin of replan_modes_fail.cpp: both Replan policies use one mode.
#include "mini_domain.hpp"
int main() {
    return static_cast<int>(
        hybrid::planner<mini::domain, hybrid::Replan<mini::first_check, hybrid::replan_mode::incremental>,
                        hybrid::Replan<mini::second_check, hybrid::replan_mode::incremental>>::strategies()
            .kinds.size());
}
