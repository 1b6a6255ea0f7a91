#pragma once
// 64-bit FNV-1a (Fowler–Noll–Vo): h ← (h xor byte)·prime from the offset basis. The hash of the
// named random streams, of the scenario document in the manifest and of the physics state.
#include <cstdint>
#include <string_view>

namespace stringnet {

inline constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ULL;

/// One byte into the hash.
constexpr std::uint64_t fnv1a_byte(std::uint64_t h, unsigned char byte) {
  return (h ^ byte) * 0x100000001b3ULL;
}

/// FNV-1a of a text.
constexpr std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = kFnvOffsetBasis;
  for (char c : s) h = fnv1a_byte(h, static_cast<unsigned char>(c));
  return h;
}

}  // namespace stringnet
