#include <gtest/gtest.h>
TEST(ContactProblems, Placeholder) {}
