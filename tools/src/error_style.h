// The command line's error style (docs/robustness.md "Error style"): errors located in a file read
// "FILE:LINE:COL: error: message", the rest "parallax9 <command>: error: message", with the
// offending value quoted. Helpers shared by the subcommands' files.
#pragma once

#include <cstdio>
#include <filesystem>
#include <ostream>
#include <streambuf>
#include <string>
#include <system_error>
#include <utility>

#include "tier1/diagnostic.h"

namespace p9::tools {

// A value from the command line or a path, in single quotes, never shortened (QuoteForMessage
// shortens file contents to 40 characters); control bytes as \xNN.
inline std::string QuoteValue(const std::string& value) {
  std::string out = "'";
  for (const char c : value) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", byte);
      out += hex;
    } else {
      out += c;
    }
  }
  return out + "'";
}

// "parallax9 <command>: error: <message>" on stderr.
inline void CommandError(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "parallax9 %s: error: %s\n", command.c_str(), message.c_str());
}

// An input file the command reads: "" when it can be opened, else the problem ("no such file").
inline std::string InputProblem(const std::filesystem::path& path, bool folder_allowed) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status) && !folder_allowed) return "it is a folder";
  return "";
}

// Creates the folder output goes to: "" or the problem, naming the option and its value.
inline std::string CreateOutputFolder(const std::string& option, const std::filesystem::path& folder) {
  if (folder.empty()) return "";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!ec && !std::filesystem::is_directory(folder, ec)) ec = std::make_error_code(std::errc::not_a_directory);
  if (!ec) return "";
  return option + " " + QuoteValue(folder.string()) + ": cannot create the output folder: " + ec.message();
}

// A stream buffer that passes lines on to `to`, giving those that start with `from` the prefix
// `to_prefix` instead (the shader compiler's "validate: error:" lines become
// "parallax9 validate: error:").
class RenamedLines final : public std::streambuf {
 public:
  RenamedLines(std::ostream& to, std::string from, std::string to_prefix)
      : to_(to), from_(std::move(from)), to_prefix_(std::move(to_prefix)) {}
  RenamedLines(const RenamedLines&) = delete;
  RenamedLines& operator=(const RenamedLines&) = delete;
  ~RenamedLines() override { Pass(); }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    line_ += static_cast<char>(c);
    if (c == '\n') Pass();
    return c;
  }
  int sync() override {
    Pass();
    return 0;
  }

 private:
  void Pass() {
    if (line_.empty()) return;
    if (line_.compare(0, from_.size(), from_) == 0) line_ = to_prefix_ + line_.substr(from_.size());
    to_ << line_;
    to_.flush();
    line_.clear();
  }

  std::ostream& to_;
  std::string from_, to_prefix_, line_;
};

}  // namespace p9::tools
