// A twin of no_goal_fail.cpp: the domain states its goal.
#include "mini_domain.hpp"
struct no_goal {
    using instance = mini::instance;
    using fluents = hybrid::list<mini::on>;
    using actions = hybrid::list<mini::switch_on>;
    using checks = hybrid::list<>;
    static void initial(auto&) {}
    static void goal(auto& g) { g.require(g.template is<mini::on>(0)); }
};
int main() { return hybrid::planner<no_goal>(mini::instance{}).problem().num_atoms; }
