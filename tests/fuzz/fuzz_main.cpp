// libFuzzer's entry point for one target: FRENETIX_FUZZ_TARGET names its body.
#include "fuzz_bodies.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return frenetix::fuzz::FRENETIX_FUZZ_TARGET(data, size);
}
