// The `parallax9` command line: parses, dispatches to the chosen subcommand, maps errors to exit
// codes (0 ok, 1 bad input / failed check, 2 usage). Errors not located in a file read
// "parallax9 <command>: error: message" (docs/robustness.md "Error style"), CLI11's own included.
#include <cstdio>
#include <exception>
#include <string_view>
#include <utility>

#include "command.h"
#include "error_style.h"

namespace p9::tools {

std::vector<Command>& CommandRegistry() {
  static std::vector<Command> registry;
  return registry;
}

bool RegisterCommand(Command command) {
  CommandRegistry().push_back(std::move(command));
  return true;
}

namespace {

std::string QuotedValues(const std::vector<std::string>& values) {
  std::string out;
  for (const std::string& v : values) out += (out.empty() ? "" : " ") + QuoteValue(v);
  return out.empty() ? "''" : out;
}

// `text` without a leading `prefix` (and the spaces after it).
std::string_view Without(std::string_view text, std::string_view prefix) {
  if (text.substr(0, prefix.size()) != prefix) return text;
  text.remove_prefix(prefix.size());
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  return text;
}

// The option of `app` CLI11 names at the start of `message` ("--width: ...", "Could not convert:
// --width = x"), or null.
const CLI::Option* NamedOption(const CLI::App& app, std::string_view message) {
  const CLI::Option* best = nullptr;
  std::size_t best_length = 0;
  for (const CLI::Option* option : app.get_options()) {
    const std::string name = option->get_name();
    if (name.empty() || name.size() <= best_length) continue;
    if (message.substr(0, name.size() + 1) == name + ":" || message.find(": " + name + " = ") != std::string_view::npos) {
      best = option;
      best_length = name.size();
    }
  }
  return best;
}

// CLI11's message for a usage error, in the project's words, with the offending value quoted.
std::string DescribeParseError(const CLI::ParseError& e, const CLI::App& app) {
  const std::string what = e.what();
  const bool top = app.get_parent() == nullptr;
  const bool no_command = top && what == "A subcommand is required";
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr || (no_command && !app.remaining(true).empty())) {
    std::string out;
    for (const std::string& arg : app.remaining(true)) {
      out += out.empty() ? "" : "; ";
      const bool option = arg.size() > 1 && arg[0] == '-';
      out += (option ? "unknown option " : top ? "unknown command " : "unexpected argument ") + QuoteValue(arg);
    }
    return out.empty() ? what : out;
  }
  if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
    if (no_command) return "no command given";
    if (const std::size_t at = what.rfind(" is required"); at != std::string::npos && at + 12 == what.size()) {
      const std::string name = what.substr(0, at);
      return (name[0] == '-' ? "missing required option " : "missing required argument ") + name;
    }
    return what;
  }
  const CLI::Option* option = NamedOption(app, what);
  if (option == nullptr) return what;
  const std::string name = option->get_name();
  const std::vector<std::string>& values = option->results();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr && values.empty()) return name + " needs a value";
  if (dynamic_cast<const CLI::ConversionError*>(&e) != nullptr) {
    const std::string type = option->get_type_name();
    const std::string expected = type == "INT" || type == "UINT" ? "an integer" : type == "FLOAT" ? "a number" : type;
    return name + " " + QuotedValues(values) + " is not " + (expected.empty() ? "a valid value" : expected);
  }
  // "--width: Value 5 not in range [8 - 4096]", "--precision: rgba8 not in {...}", "--scene: File
  // does not exist: x.vmf": the value is quoted in front instead.
  std::string_view rest = Without(what, name + ":");
  rest = Without(rest, "Value");
  if (!values.empty()) {
    rest = Without(rest, values.back());
    const std::string tail = ": " + values.back();
    if (rest.size() > tail.size() && rest.substr(rest.size() - tail.size()) == tail) rest.remove_suffix(tail.size());
  }
  std::string out = name + " " + QuotedValues(values) + ": " + std::string(rest);
  const std::size_t lower = name.size() + QuotedValues(values).size() + 3;
  if (lower < out.size() && out[lower] >= 'A' && out[lower] <= 'Z') out[lower] = static_cast<char>(out[lower] - 'A' + 'a');
  return out;
}

// The subcommand being parsed when CLI11 gave up, or null (no command or an unknown one).
const CLI::App* ParsedSubcommand(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->parsed()) return sub;
  return nullptr;
}

int Main(int argc, char** argv) {
  CLI::App app{"parallax9 — parallax-corrected cubemap reflections under DirectX 9 constraints"};
  app.set_version_flag("--version", std::string("parallax9 ") + P9_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (const Command& command : CommandRegistry()) {
    const auto before = app.get_subcommands({}).size();
    auto run = command.setup(app);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) runners.emplace_back(subs.back(), std::move(run));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const CLI::App* sub = ParsedSubcommand(app);
    const std::string prefix = sub != nullptr ? "parallax9 " + sub->get_name() : std::string("parallax9");
    const std::string message = DescribeParseError(e, sub != nullptr ? *sub : app);
    std::fprintf(stderr, "%s: error: %s (see `%s --help`)\n", prefix.c_str(), message.c_str(), prefix.c_str());
    return kExitUsage;
  }
  for (auto& [sub, run] : runners) {
    if (sub->parsed()) return run();
  }
  return kExitUsage;
}

}  // namespace
}  // namespace p9::tools

int main(int argc, char** argv) {
  try {
    return p9::tools::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "parallax9: error: %s\n", e.what());
    return p9::tools::kExitFailed;
  }
}
