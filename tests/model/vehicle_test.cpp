#include "model/vehicle.h"
#include <gtest/gtest.h>
TEST(Vehicle, Placeholder) { EXPECT_EQ(cartrailer::StateIndex::Heading(0), 3); }
