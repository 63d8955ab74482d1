#pragma once
// GCC 12 reports -Wstringop-overflow, -Wrestrict and -Warray-bounds false
// positives inside libstdc++'s std::vector and std::string code once it is
// inlined into the library's functions (GCC bugs 105329, 105651; -Warray-bounds
// on a vector indexed after its length was checked and refused with a throw,
// as in with_planner), and reports them in the user's
// translation unit, with or without -Wall. Headers that build vectors and
// strings on the user's behalf bracket their code with these two macros, so
// that a user's -Werror build is not stopped by warnings about libstdc++.
// GCC 12 honours a diagnostic pragma at any level of the inlining stack, so
// the code inlined from these headers stays silent and the user's own code
// keeps every warning.
#if defined(__GNUC__) && !defined(__clang__)
#define HYBRID_GCC_FALSE_POSITIVES_OFF                                                                                 \
    _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wstringop-overflow\"")                           \
        _Pragma("GCC diagnostic ignored \"-Wrestrict\"") _Pragma("GCC diagnostic ignored \"-Warray-bounds\"")
#define HYBRID_GCC_FALSE_POSITIVES_ON _Pragma("GCC diagnostic pop")
#else
#define HYBRID_GCC_FALSE_POSITIVES_OFF
#define HYBRID_GCC_FALSE_POSITIVES_ON
#endif
