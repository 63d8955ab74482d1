// expect: must be a policy such as Pre<Check>, Interleaved<Check>, Filter<Check> or Replan<Check>, not a check type
#include "mini_domain.hpp"
int main() { return static_cast<int>(hybrid::planner<mini::domain, mini::first_check>::strategies().kinds.size()); }
