// What the error tests read back: a map parsed from bytes as "bad.bsp", with every message it
// gave, and the check that a message matching a pattern is among them.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "bspfile/bspfile.h"

namespace p9::test {

struct ParseResult {
  std::optional<BspFile> file;
  std::string messages;
};

inline ParseResult ParseBytes(const std::vector<std::byte>& bytes) {
  Diagnostics diagnostics;
  ParseResult result;
  result.file = ParseBsp(bytes, "bad.bsp", diagnostics);
  result.messages = diagnostics.ToString();
  return result;
}

}  // namespace p9::test

#define EXPECT_MESSAGE(result, pattern) \
  EXPECT_TRUE(std::regex_search((result).messages, std::regex(pattern))) << "expected /" << (pattern) << "/ in:\n" << (result).messages
