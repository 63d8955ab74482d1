// expect: hybrid: a domain's goal_bound needs static int steps(const instance&, std::span<const int> values)
#include "mini_domain.hpp"
struct lamps_left {
    static void reads(auto& r) { r.template read<mini::on>(0); }
    static int distance(const mini::instance&, std::span<const int> v) { return v[0] ? 0 : 1; }
};
struct bounded_domain : mini::domain {
    using goal_bound = lamps_left;
};
int main() { return hybrid::planner<bounded_domain>(mini::instance{}).problem().num_atoms; }
