#include "hairgan/dataset/pose.h"

#include <gtest/gtest.h>

namespace hairgan {
namespace {

TEST(PoseTest, Placeholder) {}

}  // namespace
}  // namespace hairgan
