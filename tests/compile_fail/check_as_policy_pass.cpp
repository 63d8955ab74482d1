#include "mini_domain.hpp"
int main() {
    return static_cast<int>(hybrid::planner<mini::domain, hybrid::Pre<mini::first_check>>::strategies().kinds.size());
}
