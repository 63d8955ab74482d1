// expect: hybrid: a domain must state its initial state: static void initial(auto& s) { s.set(...); }
#include "mini_domain.hpp"
struct no_initial {
    using instance = mini::instance;
    using fluents = hybrid::list<mini::on>;
    using actions = hybrid::list<mini::switch_on>;
    using checks = hybrid::list<>;
    static void goal(auto& g) { g.require(g.template is<mini::on>(0)); }
};
int main() { return hybrid::planner<no_initial>(mini::instance{}).problem().num_atoms; }
