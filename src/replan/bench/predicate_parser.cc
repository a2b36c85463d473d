// Parsing and name resolution of the predicate language (grammar in predicate.h):
//   expr := conj ('or' conj)*      conj := unary ('and' unary)*      unary := 'not' unary | atom
//   atom := '(' expr ')' | 'true' | 'false' | boolean_call | numeric_call cmp number
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "replan/bench/predicate.h"
#include "replan/bench/predicate_node.h"
#include "replan/common/strings.h"

namespace replan {
namespace {

using Node = Predicate::Node;

constexpr double kMaxPixels = 1e8;  // visible(a, n): n at most this

struct Token {
  enum class Kind { kName, kNumber, kLParen, kRParen, kComma, kCompare, kEnd } kind = Kind::kEnd;
  std::string text;
  int column = 1;  // 1-based
};

const std::vector<std::string>& NumericFunctions() {
  static const std::vector<std::string> names = {"joint", "fraction", "distance"};
  return names;
}
const std::vector<std::string>& BooleanFunctions() {
  static const std::vector<std::string> names = {"on", "inside", "visible", "same_colour"};
  return names;
}
bool Contains(const std::vector<std::string>& names, const std::string& name) {
  for (const auto& n : names) {
    if (n == name) return true;
  }
  return false;
}

std::vector<Token> Tokenize(const std::string& text) {
  std::vector<Token> tokens;
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int column = static_cast<int>(i) + 1;
    if (std::isspace(c)) {
      ++i;
    } else if (std::isalpha(c) || c == '_') {
      size_t j = i;
      while (j < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
        ++j;
      tokens.push_back({Token::Kind::kName, text.substr(i, j - i), column});
      i = j;
    } else if (std::isdigit(c) || c == '.' || c == '-' || c == '+') {
      const char* begin = text.c_str() + i;
      char* end = nullptr;
      std::strtod(begin, &end);
      if (end == begin) {
        throw PredicateError(column, fmt::format("unexpected '{}'", Printable(text.substr(i, 1))));
      }
      tokens.push_back(
          {Token::Kind::kNumber, std::string(begin, static_cast<const char*>(end)), column});
      i += static_cast<size_t>(end - begin);
    } else if (c == '(' || c == ')' || c == ',') {
      tokens.push_back({c == '('   ? Token::Kind::kLParen
                        : c == ')' ? Token::Kind::kRParen
                                   : Token::Kind::kComma,
                        std::string(1, static_cast<char>(c)), column});
      ++i;
    } else if (c == '<' || c == '>') {
      const bool equal = i + 1 < text.size() && text[i + 1] == '=';
      tokens.push_back({Token::Kind::kCompare, text.substr(i, equal ? 2 : 1), column});
      i += equal ? 2 : 1;
    } else {
      std::string hint;
      if (c == '=' || c == '!') hint = "; comparisons are <, <=, > and >=";
      if (c == '&' || c == '|') hint = "; write 'and', 'or' and 'not'";
      throw PredicateError(column,
                           fmt::format("unexpected '{}'{}", Printable(text.substr(i, 1)), hint));
    }
  }
  tokens.push_back({Token::Kind::kEnd, "", static_cast<int>(text.size()) + 1});
  return tokens;
}

class Parser {
 public:
  Parser(const std::string& text, const Scene& scene, PredicateSettings settings)
      : tokens_(Tokenize(text)), scene_(scene), settings_(settings) {}

  std::shared_ptr<const Node> ParseAll() {
    auto node = ParseOr();
    if (Peek().kind != Token::Kind::kEnd) {
      Fail(Peek(), fmt::format("expected 'and', 'or' or the end, not '{}'", Peek().text));
    }
    return node;
  }

 private:
  const Token& Peek() const { return tokens_[pos_]; }
  const Token& Next() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }
  bool PeekWord(const char* word) const {
    return Peek().kind == Token::Kind::kName && Peek().text == word;
  }
  [[noreturn]] void Fail(const Token& at, const std::string& what) const {
    throw PredicateError(at.column, what);
  }
  static std::string Describe(const Token& t) {
    return t.kind == Token::Kind::kEnd ? "the end" : fmt::format("'{}'", t.text);
  }
  void Expect(Token::Kind kind, const char* what) {
    if (Peek().kind != kind)
      Fail(Peek(), fmt::format("expected {}, not {}", what, Describe(Peek())));
    Next();
  }

  // `kind` over `operands`; a single operand of and/or is returned as it is.
  static std::shared_ptr<const Node> Combine(Node::Kind kind,
                                             std::vector<std::shared_ptr<const Node>> operands) {
    if (kind != Node::Kind::kNot && operands.size() == 1) return operands[0];
    auto node = std::make_shared<Node>();
    node->kind = kind;
    node->operands = std::move(operands);
    return node;
  }

  // Opens one nesting level at `at` ('(' or 'not'); the guard closes it.
  struct Level {
    explicit Level(Parser& p, const Token& at) : parser(p) {
      if (++parser.depth_ > kMaxPredicateDepth) {
        parser.Fail(at, fmt::format("the predicate nests deeper than {} levels of '(' and 'not'",
                                    kMaxPredicateDepth));
      }
    }
    ~Level() { --parser.depth_; }
    Parser& parser;
  };

  std::shared_ptr<const Node> ParseOr() {
    std::vector<std::shared_ptr<const Node>> operands{ParseAnd()};
    while (PeekWord("or")) {
      Next();
      operands.push_back(ParseAnd());
    }
    return Combine(Node::Kind::kOr, std::move(operands));
  }

  std::shared_ptr<const Node> ParseAnd() {
    std::vector<std::shared_ptr<const Node>> operands{ParseUnary()};
    while (PeekWord("and")) {
      Next();
      operands.push_back(ParseUnary());
    }
    return Combine(Node::Kind::kAnd, std::move(operands));
  }

  std::shared_ptr<const Node> ParseUnary() {
    if (PeekWord("not")) {
      Level level(*this, Peek());
      Next();
      return Combine(Node::Kind::kNot, {ParseUnary()});
    }
    return ParseAtom();
  }

  std::shared_ptr<const Node> ParseAtom() {
    const Token& t = Peek();
    if (t.kind == Token::Kind::kLParen) {
      Level level(*this, t);
      Next();
      auto node = ParseOr();
      Expect(Token::Kind::kRParen, "')'");
      return node;
    }
    if (t.kind != Token::Kind::kName) {
      Fail(t, fmt::format("expected a condition such as joint(j) >= 1.4, not {}", Describe(t)));
    }
    const Token name = Next();
    auto node = std::make_shared<Node>();
    node->settings = settings_;
    if (name.text == "true" || name.text == "false") {
      node->kind = name.text == "true" ? Node::Kind::kTrue : Node::Kind::kFalse;
      return node;
    }
    if (name.text == "and" || name.text == "or") {
      Fail(name, fmt::format("'{}' needs a condition on its left", name.text));
    }
    const bool numeric = Contains(NumericFunctions(), name.text);
    if (!numeric && !Contains(BooleanFunctions(), name.text)) {
      std::string best;
      int best_distance = 3;  // suggest only near misses
      for (const auto& f : Predicate::FunctionNames()) {
        const int dist = EditDistance(name.text, f);
        if (dist < best_distance) best_distance = dist, best = f;
      }
      std::string hint = best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best);
      Fail(name, fmt::format("unknown function '{}'{}; valid functions: {}", name.text, hint,
                             JoinNames(Predicate::FunctionNames())));
    }
    if (Peek().kind != Token::Kind::kLParen) {
      Fail(Peek(), fmt::format("expected '(' after '{}', not {}", name.text, Describe(Peek())));
    }
    Next();
    std::vector<Token> args;
    while (true) {
      const Token& arg = Peek();
      if (arg.kind != Token::Kind::kName && arg.kind != Token::Kind::kNumber) {
        Fail(arg, fmt::format("expected an argument of '{}', not {}", name.text, Describe(arg)));
      }
      args.push_back(Next());
      if (Peek().kind == Token::Kind::kComma) {
        Next();
        continue;
      }
      Expect(Token::Kind::kRParen, "',' or ')'");
      break;
    }
    if (numeric) {
      ResolveNumeric(name, args, *node);
      ParseComparison(name, *node);
    } else {
      ResolveBoolean(name, args, *node);
    }
    return node;
  }

  void CheckArgCount(const Token& name, const std::vector<Token>& args, size_t lo, size_t hi,
                     const char* usage) const {
    if (args.size() < lo || args.size() > hi) {
      Fail(name, fmt::format("'{}' takes {} argument{} ({}), not {}", name.text,
                             lo == hi ? std::to_string(lo) : fmt::format("{} or {}", lo, hi),
                             hi == 1 ? "" : "s", usage, args.size()));
    }
  }

  void RequireName(const Token& arg, const char* what) const {
    if (arg.kind != Token::Kind::kName) {
      Fail(arg, fmt::format("expected {} name, not the number {}", what, arg.text));
    }
  }

  [[noreturn]] void FailUnknown(const Token& arg, const char* kind, const char* kinds,
                                const std::vector<std::string>& valid) const {
    std::vector<std::string> close = ClosestNames(arg.text, valid);
    Fail(arg, fmt::format("unknown {} '{}' in scene '{}'; closest {}: {}", kind, arg.text,
                          scene_.name(), kinds, close.empty() ? "(none)" : JoinNames(close)));
  }

  const Articulation* ResolveArticulation(const Token& arg) const {
    RequireName(arg, "an articulation");
    const Articulation* art = scene_.FindArticulation(arg.text);
    if (!art) FailUnknown(arg, "articulation", "articulations", scene_.ArticulationNames());
    return art;
  }

  PointRef ResolvePoint(const Token& arg) const {
    RequireName(arg, "a point");
    auto p = scene_.FindPoint(arg.text);
    if (!p) FailUnknown(arg, "point", "points", scene_.PointNames());
    return *p;
  }

  int ResolveObject(const Token& arg) const {
    RequireName(arg, "an object");
    const auto& objects = scene_.objects();
    for (size_t i = 0; i < objects.size(); ++i) {
      if (objects[i].name == arg.text) return static_cast<int>(i);
    }
    FailUnknown(arg, "object", "objects", scene_.ObjectNames());
  }

  void ResolveNumeric(const Token& name, const std::vector<Token>& args, Node& node) const {
    node.kind = Node::Kind::kCompare;
    if (name.text == "distance") {
      CheckArgCount(name, args, 2, 2, "two points");
      node.quantity = Node::Quantity::kDistance;
      node.point_a = ResolvePoint(args[0]);
      node.point_b = ResolvePoint(args[1]);
      return;
    }
    CheckArgCount(name, args, 1, 1, "an articulation");
    node.quantity = name.text == "joint" ? Node::Quantity::kJoint : Node::Quantity::kFraction;
    node.articulation = ResolveArticulation(args[0]);
  }

  void ParseComparison(const Token& name, Node& node) {
    const Token& op = Peek();
    if (op.kind != Token::Kind::kCompare) {
      Fail(op, fmt::format("'{}(...)' is a number: compare it with <, <=, > or >=, not {}",
                           name.text, Describe(op)));
    }
    Next();
    node.op = op.text == "<"    ? Node::Op::kLess
              : op.text == "<=" ? Node::Op::kLessEqual
              : op.text == ">"  ? Node::Op::kGreater
                                : Node::Op::kGreaterEqual;
    const Token& value = Peek();
    if (value.kind != Token::Kind::kNumber) {
      Fail(value, fmt::format("expected a number after '{}', not {}", op.text, Describe(value)));
    }
    node.value = std::strtod(value.text.c_str(), nullptr);
    if (!std::isfinite(node.value)) Fail(value, fmt::format("'{}' is not finite", value.text));
    Next();
  }

  void ResolveBoolean(const Token& name, const std::vector<Token>& args, Node& node) const {
    if (name.text == "visible") {
      CheckArgCount(name, args, 1, 2, "an object and an optional pixel count");
      node.kind = Node::Kind::kVisible;
      node.object_a = ResolveObject(args[0]);
      node.min_pixels = settings_.visible_min_pixels;
      if (args.size() == 2) {
        const Token& n = args[1];
        const double pixels =
            n.kind == Token::Kind::kNumber ? std::strtod(n.text.c_str(), nullptr) : -1;
        if (!(pixels >= 1 && pixels <= kMaxPixels) || pixels != std::floor(pixels)) {
          Fail(n, fmt::format("the pixel count of 'visible' must be a whole number within [1, {}], "
                              "not '{}'",
                              static_cast<int>(kMaxPixels), n.text));
        }
        node.min_pixels = static_cast<int>(pixels);
      }
      return;
    }
    CheckArgCount(name, args, 2, 2, "two objects");
    node.object_a = ResolveObject(args[0]);
    node.object_b = ResolveObject(args[1]);
    if (node.object_a == node.object_b) {
      Fail(args[1], fmt::format("'{}' needs two different objects", name.text));
    }
    if (name.text == "same_colour") {
      node.kind = Node::Kind::kSameColour;
      return;
    }
    node.kind = name.text == "on" ? Node::Kind::kOn : Node::Kind::kInside;
    node.box_a = ObjectBoxOf(scene_, node.object_a);
    node.box_b = ObjectBoxOf(scene_, node.object_b);
    if (node.kind == Node::Kind::kInside) {
      const SceneObject& b = scene_.objects()[node.object_b];
      for (const Part& part : b.parts) {
        if (part.name == b.name + "_inside") node.inside_site = part.site_id;
      }
    }
  }

  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int depth_ = 0;  // open '(' and 'not' levels
  const Scene& scene_;
  PredicateSettings settings_;
};

}  // namespace

const std::vector<std::string>& Predicate::FunctionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = NumericFunctions();
    for (const auto& n : BooleanFunctions()) all.push_back(n);
    return all;
  }();
  return names;
}

Predicate::Predicate() : text_("true"), root_(std::make_shared<Node>()) {}

Predicate Predicate::Parse(const std::string& text, const Scene& scene,
                           PredicateSettings settings) {
  Predicate p;
  p.text_ = text;
  p.scene_ = &scene;
  p.root_ = Parser(text, scene, settings).ParseAll();
  return p;
}

}  // namespace replan
