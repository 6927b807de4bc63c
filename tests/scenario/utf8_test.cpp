// core/utf8: well-formed UTF-8 is accepted, everything else is found and replaced byte by byte.
#include "core/utf8.hpp"

#include <gtest/gtest.h>

namespace hvisim::utf8 {
namespace {

TEST(Utf8, AcceptsAsciiAndWellFormedSequences) {
  EXPECT_TRUE(is_valid(""));
  EXPECT_TRUE(is_valid("runs/sphere_on_plate"));
  EXPECT_TRUE(is_valid("9.53 \xC2\xB5m, 30\xC2\xB0, \xE2\x82\xAC, \xF0\x9F\x9A\x80, \xF4\x8F\xBF\xBF"));
}

TEST(Utf8, RejectsMalformedSequences) {
  for (const char* bad : {"\xFF", "\x80", "\xC0\xAF", "\xC2", "\xE0\x80\xAF", "\xED\xA0\x80",
                          "\xF4\x90\x80\x80", "\xF0\x9F\x9A", "a\xE2\x82"})
    EXPECT_FALSE(is_valid(bad)) << testing::PrintToString(std::string(bad));
}

TEST(Utf8, ReplacesEachInvalidByteAndKeepsTheRest) {
  EXPECT_EQ(with_invalid_replaced("a\xFF"
                                  "b"),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(with_invalid_replaced("\xC2\xB5m\xE2\x82"), "\xC2\xB5m\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_TRUE(is_valid(with_invalid_replaced("\x80\xC0\xAF\xED\xA0\x80\xF4\x90\x80\x80")));
}

}  // namespace
}  // namespace hvisim::utf8
