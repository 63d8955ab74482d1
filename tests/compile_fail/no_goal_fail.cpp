// expect: hybrid: a domain must state its goal: static void goal(auto& g) { g.require(...); }
#include "mini_domain.hpp"
struct no_goal {
    using instance = mini::instance;
    using fluents = hybrid::list<mini::on>;
    using actions = hybrid::list<mini::switch_on>;
    using checks = hybrid::list<>;
    static void initial(auto&) {}
};
int main() { return hybrid::planner<no_goal>(mini::instance{}).problem().num_atoms; }
