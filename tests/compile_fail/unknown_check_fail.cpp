// expect: a policy names a check that the domain does not have
#include "mini_domain.hpp"
int main() {
    return static_cast<int>(hybrid::planner<mini::domain, hybrid::Pre<mini::other_check>>::strategies().kinds.size());
}
