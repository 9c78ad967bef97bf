// `// SKIP:` expressions: a recursive-descent parser with C precedence over $NAME and integers.
// Bounded for hostile input: literals fit in 32 bits, trees are at most kMaxDepth deep (so
// neither the parser nor Evaluate can exhaust the stack) and arithmetic wraps instead of
// overflowing.
#include <cctype>
#include <algorithm>
#include <limits>

#include "shadercompile/combo.h"

namespace p9 {

struct SkipExpr::Node {
  std::string op;  // "" = literal, "$" = variable, else the operator
  std::int64_t value = 0;
  std::string name;
  std::shared_ptr<const Node> a, b;
  int depth = 1;  // of the subtree
};

namespace {

using NodePtr = std::shared_ptr<const SkipExpr::Node>;

// Far beyond any real SKIP line (Source's deepest have a few levels of parentheses).
constexpr int kMaxDepth = 256;

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  NodePtr Parse(std::string* error) {
    NodePtr root = Binary(0);
    Skip();
    if (root && pos_ != s_.size()) Fail("unexpected '" + s_.substr(pos_, 1) + "'");
    if (!error_.empty()) {
      if (error) *error = error_;
      return nullptr;
    }
    return root;
  }

 private:
  // Binary operators by precedence level, lowest first.
  static const std::vector<std::vector<std::string>>& Levels() {
    static const std::vector<std::vector<std::string>> levels{
        {"||"}, {"&&"}, {"==", "!="}, {"<=", ">=", "<", ">"}, {"+", "-"}, {"*", "/"}};
    return levels;
  }

  NodePtr Binary(std::size_t level) {
    if (level == Levels().size()) return Unary();
    NodePtr left = Binary(level + 1);
    while (left) {
      const std::string op = Match(Levels()[level]);
      if (op.empty()) break;
      NodePtr right = Binary(level + 1);
      if (!right) return nullptr;
      left = MakeNode(op, left, right);
    }
    return left;
  }

  NodePtr MakeNode(const std::string& op, NodePtr a, NodePtr b) {
    const int depth = 1 + std::max(a->depth, b ? b->depth : 0);
    if (depth > kMaxDepth) return Fail("expression nests deeper than " + std::to_string(kMaxDepth) + " levels");
    return std::make_shared<SkipExpr::Node>(SkipExpr::Node{op, 0, {}, std::move(a), std::move(b), depth});
  }

  // Parentheses and prefix operators recurse before any node exists; this bounds that recursion.
  bool Enter() {
    if (++nesting_ <= kMaxDepth) return true;
    Fail("expression nests deeper than " + std::to_string(kMaxDepth) + " levels");
    return false;
  }

  NodePtr Unary() {
    Skip();
    if (pos_ < s_.size() && (s_[pos_] == '!' || s_[pos_] == '-') && s_.compare(pos_, 2, "!=") != 0) {
      const std::string op(1, s_[pos_++]);
      if (!Enter()) return nullptr;
      NodePtr operand = Unary();
      --nesting_;
      if (!operand) return nullptr;
      return MakeNode(op == "-" ? "neg" : "!", operand, nullptr);
    }
    return Primary();
  }

  NodePtr Primary() {
    Skip();
    if (pos_ >= s_.size()) return Fail("expression ends early");
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      if (!Enter()) return nullptr;
      NodePtr inner = Binary(0);
      --nesting_;
      Skip();
      if (!inner) return nullptr;
      if (pos_ >= s_.size() || s_[pos_] != ')') return Fail("missing ')'");
      ++pos_;
      return inner;
    }
    if (c == '$') {
      const std::size_t start = ++pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      if (pos_ == start) return Fail("'$' without a combo name");
      return std::make_shared<SkipExpr::Node>(SkipExpr::Node{"$", 0, s_.substr(start, pos_ - start), nullptr, nullptr, 1});
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      const std::size_t start = pos_;
      std::int64_t value = 0;
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
        value = value * 10 + (s_[pos_++] - '0');
        if (value > std::numeric_limits<std::int32_t>::max()) {
          pos_ = start;
          return Fail("integer does not fit in 32 bits");
        }
      }
      return std::make_shared<SkipExpr::Node>(SkipExpr::Node{"", value, {}, nullptr, nullptr, 1});
    }
    return Fail(std::string("unexpected '") + c + "'");
  }

  std::string Match(const std::vector<std::string>& ops) {
    Skip();
    for (const std::string& op : ops) {
      if (s_.compare(pos_, op.size(), op) != 0) continue;
      // '<' must not eat '<=', '!' handled in Unary, '|'/'&' alone are not operators.
      pos_ += op.size();
      return op;
    }
    return {};
  }

  void Skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }

  NodePtr Fail(const std::string& message) {
    if (error_.empty()) error_ = message + " at column " + std::to_string(pos_ + 1);
    return nullptr;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
  int nesting_ = 0;
  std::string error_;
};

// Two's-complement wrapping instead of signed overflow (undefined behaviour).
std::int64_t Wrap(std::uint64_t value) { return static_cast<std::int64_t>(value); }

std::int64_t Eval(const SkipExpr::Node& n, const std::map<std::string, int>& values) {
  if (n.op.empty()) return n.value;
  if (n.op == "$") {
    auto it = values.find(n.name);
    return it == values.end() ? 0 : it->second;
  }
  const std::int64_t a = Eval(*n.a, values);
  if (n.op == "!") return !a;
  if (n.op == "neg") return Wrap(0u - static_cast<std::uint64_t>(a));
  if (n.op == "&&") return a && Eval(*n.b, values);
  if (n.op == "||") return a || Eval(*n.b, values);
  const std::int64_t b = Eval(*n.b, values);
  if (n.op == "==") return a == b;
  if (n.op == "!=") return a != b;
  if (n.op == "<") return a < b;
  if (n.op == ">") return a > b;
  if (n.op == "<=") return a <= b;
  if (n.op == ">=") return a >= b;
  if (n.op == "+") return Wrap(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(b));
  if (n.op == "-") return Wrap(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
  if (n.op == "*") return Wrap(static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b));
  // "/": division by zero reads as 0 rather than trapping; INT64_MIN / -1 wraps like negation.
  if (b == 0) return 0;
  if (b == -1) return Wrap(0u - static_cast<std::uint64_t>(a));
  return a / b;
}

}  // namespace

SkipExpr::SkipExpr() = default;
SkipExpr::SkipExpr(std::shared_ptr<const Node> root, std::string text, int line)
    : root_(std::move(root)), text_(std::move(text)), line_(line) {}

std::int64_t SkipExpr::Evaluate(const std::map<std::string, int>& values) const {
  return root_ ? Eval(*root_, values) : 0;
}

std::optional<SkipExpr> ParseSkipExpr(const std::string& expr, int line, std::string* error) {
  Parser parser(expr);
  NodePtr root = parser.Parse(error);
  if (!root) return std::nullopt;
  return SkipExpr(root, expr, line);
}

}  // namespace p9
