// Whether this test binary runs under a sanitizer, whose runtime makes a
// step several times slower: the heavy sample studies draw fewer samples
// there (docs/testing.md).
#pragma once

namespace mm::testing {

constexpr bool under_sanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

// A heavy study's sample count: n in the normal build, a fifth of it under
// a sanitizer, where the run is about memory and undefined behaviour, not
// statistics (docs/testing.md, "How long CI takes").
constexpr int study_samples(int n) { return under_sanitizer() ? (n >= 5 ? n / 5 : 1) : n; }

}  // namespace mm::testing
