#pragma once
// Comparisons of front-end results for tests: two searches that must be the
// same to the last bit.
#include <gtest/gtest.h>

#include <vector>

#include "cartrailer/plan/front_end.h"

namespace cartrailer::test_support {

inline void ExpectSameSegments(const std::vector<FrontEndSegment>& a, const std::vector<FrontEndSegment>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].direction, b[i].direction) << "segment " << i;
    EXPECT_EQ(a[i].length, b[i].length) << "segment " << i;
    EXPECT_EQ(a[i].steer_start, b[i].steer_start) << "segment " << i;
    EXPECT_EQ(a[i].steer_end, b[i].steer_end) << "segment " << i;
  }
}

}  // namespace cartrailer::test_support
