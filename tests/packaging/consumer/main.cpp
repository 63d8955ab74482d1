// A user's program: includes the library's headers and uses the SAT vocabulary.
#if __has_include(<hybrid/sat.hpp>)
#include <hybrid/sat.hpp>
#endif
#if __has_include(<hybrid/plan.hpp>)
#include <hybrid/plan.hpp>
#endif
#include <hybrid/sat/types.hpp>

#include <cstdio>

int main() {
    using hybrid::sat::lit;
    constexpr lit x = lit::from_dimacs(-3);
    static_assert(x.variable() == 2 && x.negated() && (~x).to_dimacs() == 3);
    std::printf("hybrid consumer: literal %d is variable %d\n", x.to_dimacs(), x.variable());
    return 0;
}
