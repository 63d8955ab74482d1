// expect: a check is given two policies; give each check at most one
#include "mini_domain.hpp"
int main() {
    return static_cast<int>(hybrid::planner<mini::domain, hybrid::Filter<mini::first_check>,
                                            hybrid::Interleaved<mini::first_check>>::strategies()
                                .kinds.size());
}
