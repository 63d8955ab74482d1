// A twin of unknown_check_fail.cpp: the policy names a check of the domain.
#include "mini_domain.hpp"
int main() {
    return static_cast<int>(hybrid::planner<mini::domain, hybrid::Pre<mini::second_check>>::strategies().kinds.size());
}
