// What the fuzz targets share: the entry point libFuzzer (scripts/fuzz) and the replay
// (replay_main.cpp, in every normal preset) both call, and the bytes as text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace aerobull::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace aerobull::fuzz
