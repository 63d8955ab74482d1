// Fuzz target: manipulation::parse_instance on arbitrary bytes parsed as JSON (instance_target.hpp).
#include "manipulation/domain.hpp"
#include "manipulation/load.hpp"

#include "instance_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using planner = hybrid::planner<manipulation::domain, hybrid::Interleaved<manipulation::robots_check>,
                                    hybrid::Interleaved<manipulation::payload_check>>;
    return fuzz::instance_target<planner>(data, size, manipulation::parse_instance);
}
