// expect: is<F>(args...) on a boolean fluent takes exactly its arguments
#include "mini_domain.hpp"
struct arity_domain : mini::domain {
    static void goal(auto& g) { g.require(g.template is<mini::on>(0, 1)); }
};
int main() { return hybrid::model::lower<arity_domain>(mini::instance{}).num_atoms; }
