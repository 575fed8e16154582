// libFuzzer target: the OFF reader, then write and re-read (see read_round_trip.hpp).
#include "fuzz/read_round_trip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mesh567::fuzz::read_round_trip(data, size, mesh567::MeshFormat::off);
  return 0;
}
