// A twin of two_policies_fail.cpp: each check gets one policy.
#include "mini_domain.hpp"
int main() {
    return static_cast<int>(hybrid::planner<mini::domain, hybrid::Filter<mini::first_check>,
                                            hybrid::Interleaved<mini::second_check>>::strategies()
                                .kinds.size());
}
