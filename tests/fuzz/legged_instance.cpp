// Fuzz target: legged::parse_instance on arbitrary bytes parsed as JSON (instance_target.hpp).
#include "legged/domain.hpp"
#include "legged/load.hpp"

#include "instance_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using planner =
        hybrid::planner<legged::domain, hybrid::Interleaved<legged::leg_reach>, hybrid::Interleaved<legged::balance>>;
    return fuzz::instance_target<planner>(data, size, legged::parse_instance);
}
