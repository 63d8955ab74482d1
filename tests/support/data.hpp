#pragma once
// Where the tests find the instances and reference data that ship with the
// repository: examples/<domain>/instances/ and tests/data/reference/.
#include <string>

namespace test_support {

/// A shipped instance file named by domain and file: "legged/ll-01.json" is
/// examples/legged/instances/ll-01.json, "manipulation/slack/rm-01-h1.json" is
/// examples/manipulation/instances/slack/rm-01-h1.json.
inline std::string instance_file(const std::string& domain_file) {
    const auto slash = domain_file.find('/');
    return std::string(HYBRID_EXAMPLES_DIR) + "/" + domain_file.substr(0, slash) + "/instances/" +
           domain_file.substr(slash + 1);
}

/// A file of the shipped reference data: "expected.json", "tiny/tl-01.json",
/// "tables/leg_10x10.txt", "cnf/php-6-5.cnf" (origin in its README.md).
inline std::string reference_file(const std::string& relative) {
    return std::string(HYBRID_REFERENCE_DIR) + "/" + relative;
}

} // namespace test_support
