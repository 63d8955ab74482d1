// A user's program: includes the library's headers and uses the SAT vocabulary,
// and finds the generated version header with the version of the package.
#if __has_include(<hybrid/sat.hpp>)
#include <hybrid/sat.hpp>
#endif
#if __has_include(<hybrid/plan.hpp>)
#include <hybrid/plan.hpp>
#endif
#include <hybrid/sat/types.hpp>
#include <hybrid/version.hpp>

#include <cstdio>

int main() {
    using hybrid::sat::lit;
    constexpr lit x = lit::from_dimacs(-3);
    static_assert(x.variable() == 2 && x.negated() && (~x).to_dimacs() == 3);
    static_assert(hybrid::version == EXPECTED_HYBRID_VERSION, "hybrid/version.hpp disagrees with the package");
    std::printf("hybrid consumer %s: literal %d is variable %d\n", HYBRID_VERSION_STRING, x.to_dimacs(), x.variable());
    return 0;
}
