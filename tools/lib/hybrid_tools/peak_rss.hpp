#pragma once
// Peak resident memory is a property of the process, not of the library: the
// tools measure it (getrusage) and fill statistics::peak_rss_mb.
#include <sys/resource.h>
#include <hybrid/detail/gcc_false_positives.hpp>

HYBRID_GCC_FALSE_POSITIVES_OFF
namespace hybrid::tools {

/// Peak resident set of this process, in MiB.
inline double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

} // namespace hybrid::tools
HYBRID_GCC_FALSE_POSITIVES_ON
