// A twin of fluent_arity_fail.cpp: is<on> gets its one argument.
#include "mini_domain.hpp"
struct arity_domain : mini::domain {
    static void goal(auto& g) { g.require(g.template is<mini::on>(0)); }
};
int main() { return hybrid::model::lower<arity_domain>(mini::instance{}).num_atoms; }
