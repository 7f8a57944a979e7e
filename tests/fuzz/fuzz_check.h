#pragma once
// A harness's own check of a documented property of what it fuzzes: a
// failure is a finding, so it aborts (libFuzzer then saves the input) rather
// than throwing, which the harness would take for a refused input.
#include <cstdio>
#include <cstdlib>

namespace cartrailer::fuzz {

inline void Check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
  }
}

}  // namespace cartrailer::fuzz
