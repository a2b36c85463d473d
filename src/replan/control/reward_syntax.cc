#include "replan/control/reward_syntax.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace replan {
namespace {

constexpr std::string_view kCallExample = "minimize_l2_distance_reward(\"palm\", \"blue_mug\")";

enum class TokenKind {
  kName,
  kString,
  kNumber,
  kLParen,
  kRParen,
  kComma,
  kEquals,
  kSemicolon,
  kSign,  // '-' or '+'
  kNewline,
  kOther,    // any other ASCII punctuation: '.', '[', '*', ...
  kInvalid,  // a lexing error; `error` says what
  kEnd,
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;
  SourcePos pos;
  bool line_start = false;  // first token of its line
  std::string error;        // kInvalid only
};

// 'text', built by appending (GCC 12 warns falsely on "'" + std::string(...)).
std::string Quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '\'';
  out += text;
  out += '\'';
  return out;
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsNameChar(char c) { return IsNameStart(c) || IsDigit(c); }

std::string_view TrimLeft(std::string_view s) {
  size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

// Splits a program block into tokens. Comments and spaces are dropped; newlines are kept so the
// parser can tell statements apart and skip them inside parentheses.
class Lexer {
 public:
  Lexer(std::string_view text, int first_line) : text_(text), line_(first_line) {}

  // Every token of the text, ending with kEnd.
  std::vector<Token> Run() {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\n') {
        Push(TokenKind::kNewline, i_, i_ + 1);
        ++line_;
        line_begin_ = i_;
        at_line_start_ = true;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++i_;
      } else if (c == '#') {
        while (i_ < text_.size() && text_[i_] != '\n') ++i_;
      } else if (IsNameStart(c)) {
        size_t end = i_;
        while (end < text_.size() && IsNameChar(text_[end])) ++end;
        Push(TokenKind::kName, i_, end);
      } else if (IsDigit(c) || (c == '.' && i_ + 1 < text_.size() && IsDigit(text_[i_ + 1]))) {
        LexNumber();
      } else if (c == '"' || c == '\'') {
        LexString();
      } else if (static_cast<unsigned char>(c) >= 0x80) {
        LexNonAscii();
      } else {
        TokenKind kind = TokenKind::kOther;
        if (c == '(') kind = TokenKind::kLParen;
        if (c == ')') kind = TokenKind::kRParen;
        if (c == ',') kind = TokenKind::kComma;
        if (c == '=') kind = TokenKind::kEquals;
        if (c == ';') kind = TokenKind::kSemicolon;
        if (c == '-' || c == '+') kind = TokenKind::kSign;
        Push(kind, i_, i_ + 1);
      }
    }
    Push(TokenKind::kEnd, i_, i_);
    return std::move(tokens_);
  }

 private:
  // Appends a token for text_[begin, end) and moves past it.
  void Push(TokenKind kind, size_t begin, size_t end, std::string error = {}) {
    Token t;
    t.kind = kind;
    t.text = text_.substr(begin, end - begin);
    t.pos = {line_, static_cast<int>(begin - line_begin_) + 1};
    t.line_start = at_line_start_;
    t.error = std::move(error);
    tokens_.push_back(std::move(t));
    at_line_start_ = false;
    i_ = end;
  }

  void LexNumber() {
    size_t end = i_;
    while (end < text_.size() && IsDigit(text_[end])) ++end;
    if (end < text_.size() && text_[end] == '.') {
      ++end;
      while (end < text_.size() && IsDigit(text_[end])) ++end;
    }
    if (end < text_.size() && (text_[end] == 'e' || text_[end] == 'E')) {
      size_t exp = end + 1;
      if (exp < text_.size() && (text_[exp] == '+' || text_[exp] == '-')) ++exp;
      if (exp < text_.size() && IsDigit(text_[exp])) {
        end = exp;
        while (end < text_.size() && IsDigit(text_[end])) ++end;
      }
    }
    if (end < text_.size() && IsNameChar(text_[end])) {
      // "0.5m", "10s": a unit glued to the number.
      size_t word = end;
      while (word < text_.size() && IsNameChar(text_[word])) ++word;
      Push(TokenKind::kInvalid, i_, word,
           Quoted(text_.substr(i_, word - i_)) +
               " is not a number; write plain numbers without units (metres and seconds are "
               "implied)");
      return;
    }
    Push(TokenKind::kNumber, i_, end);
  }

  void LexString() {
    const char quote = text_[i_];
    size_t end = i_ + 1;
    while (end < text_.size() && text_[end] != quote && text_[end] != '\n') {
      end += (text_[end] == '\\' && end + 1 < text_.size() && text_[end + 1] != '\n') ? 2 : 1;
    }
    if (end >= text_.size() || text_[end] != quote) {
      Push(TokenKind::kInvalid, i_, end,
           std::string("unterminated string; close it with ") + quote + " on the same line");
      return;
    }
    Push(TokenKind::kString, i_, end + 1);
  }

  void LexNonAscii() {
    // Report the whole UTF-8 sequence, e.g. a typographic quote.
    size_t end = i_ + 1;
    while (end < text_.size() && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) ++end;
    Push(TokenKind::kInvalid, i_, end,
         "unexpected character " + Quoted(text_.substr(i_, end - i_)) +
             "; use only plain ASCII, with straight quotes \" or '");
  }

  std::string_view text_;
  size_t i_ = 0;
  int line_;
  size_t line_begin_ = 0;
  bool at_line_start_ = true;
  std::vector<Token> tokens_;
};

std::string Unescape(std::string_view quoted) {
  std::string out;
  const std::string_view body = quoted.substr(1, quoted.size() - 2);
  out.reserve(body.size());
  for (size_t i = 0; i < body.size(); ++i) {
    if (body[i] == '\\' && i + 1 < body.size()) {
      const char next = body[++i];
      out += next == 'n' ? '\n' : next == 't' ? '\t' : next;
    } else {
      out += body[i];
    }
  }
  return out;
}

std::string Describe(const Token& t) {
  if (t.kind == TokenKind::kEnd) return "the end of the program";
  if (t.kind == TokenKind::kNewline) return "the end of the line";
  return Quoted(t.text);
}

// Reads statements of the form `name(arg, key=value, ...)` separated by newlines or ';'.
class CallParser {
 public:
  CallParser(std::vector<Token> tokens, std::vector<ProgramError>* errors)
      : tokens_(std::move(tokens)), errors_(errors) {}

  // Every well-formed call, in order.
  std::vector<Call> Run() {
    std::vector<Call> calls;
    while (Peek().kind != TokenKind::kEnd) {
      if (Peek().kind == TokenKind::kNewline || Peek().kind == TokenKind::kSemicolon) {
        Next();
        continue;
      }
      Call call;
      depth_ = 0;
      const size_t start = next_;
      if (!ParseCall(&call)) {
        // A refused statement loses at least its first token: `from(...)` looks like the start
        // of a call, where recovery stops, and would otherwise be parsed again forever.
        if (next_ == start) Next();
        Recover();
        continue;
      }
      calls.push_back(std::move(call));
      if (Peek().kind == TokenKind::kSemicolon) {
        Next();  // another call may follow on the same line
        continue;
      }
      if (Peek().kind != TokenKind::kNewline && Peek().kind != TokenKind::kEnd &&
          !StartsCall(Peek(), Peek(1))) {
        Error(Peek().pos, "expected a new line or ';' after the call, found " + Describe(Peek()) +
                              "; write one call per line");
        Recover();
      }
    }
    return calls;
  }

 private:
  const Token& Peek(size_t ahead = 0) const {
    const size_t i = next_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }

  const Token& Next() {
    const Token& t = Peek();
    if (next_ + 1 < tokens_.size()) ++next_;
    return t;
  }

  void Error(SourcePos pos, std::string message) {
    errors_->push_back({pos.line, pos.column, std::move(message)});
  }

  // True for `name(` at the start of a line: where a new statement most likely begins.
  static bool StartsCall(const Token& a, const Token& b) {
    return a.line_start && a.kind == TokenKind::kName && b.kind == TokenKind::kLParen;
  }

  // Skips newlines inside an argument list; true when at least one was skipped.
  bool SkipNewlines() {
    bool skipped = false;
    while (Peek().kind == TokenKind::kNewline) {
      Next();
      skipped = true;
    }
    return skipped;
  }

  // After an error: skips to the end of the statement, or to the next line that starts a call
  // when a parenthesis was left open.
  void Recover() {
    int depth = depth_;
    while (Peek().kind != TokenKind::kEnd) {
      if (StartsCall(Peek(), Peek(1))) return;
      const Token& t = Next();
      if (t.kind == TokenKind::kLParen) ++depth;
      if (t.kind == TokenKind::kRParen) --depth;
      if (t.kind == TokenKind::kNewline && depth <= 0) return;
    }
  }

  bool ParseCall(Call* call) {
    const Token& t = Peek();
    if (t.kind == TokenKind::kInvalid) {
      Error(t.pos, t.error);
      return false;
    }
    if (t.kind != TokenKind::kName) {
      Error(t.pos, "expected a reward call such as " + std::string(kCallExample) + ", found " +
                       Describe(t));
      return false;
    }
    const Token& after = Peek(1);
    if (t.text == "import" || t.text == "from") {
      Error(t.pos, "imports are not allowed; the reward functions need no import");
      return false;
    }
    if (after.kind == TokenKind::kEquals) {
      Error(t.pos,
            "assignments are not allowed; write only reward calls, one per line, with "
            "literal arguments");
      return false;
    }
    if (after.kind == TokenKind::kOther && after.text == ".") {
      Error(t.pos, "write the function name alone, without the prefix " +
                       Quoted(std::string(t.text) + "."));
      return false;
    }
    if (after.kind != TokenKind::kLParen) {
      Error(t.pos, Quoted(t.text) + " is not a reward call; write only calls such as " +
                       std::string(kCallExample) + ", one per line");
      return false;
    }
    call->name = std::string(t.text);
    call->pos = t.pos;
    Next();
    const Token& open = Next();
    depth_ = 1;
    if (!ParseArguments(call, open)) return false;
    depth_ = 0;
    return true;
  }

  bool ParseArguments(Call* call, const Token& open) {
    bool seen_keyword = false;
    while (true) {
      bool crossed = SkipNewlines();
      if (Peek().kind == TokenKind::kRParen) {
        Next();
        return true;
      }
      if (crossed && StartsCall(Peek(), Peek(1))) return MissingParen(*call, open);
      CallArg arg;
      if (Peek().kind == TokenKind::kName && Peek(1).kind == TokenKind::kEquals) {
        arg.keyword = std::string(Peek().text);
        arg.pos = Peek().pos;
        Next();
        Next();
        seen_keyword = true;
      } else {
        arg.pos = Peek().pos;
        if (seen_keyword) {
          Error(arg.pos,
                "positional argument after a keyword argument; give it by name, e.g. "
                "primary_reward=True, or move it before the keyword arguments");
          return false;
        }
      }
      if (!ParseValue(&arg.value)) return false;
      call->args.push_back(std::move(arg));
      crossed = SkipNewlines();
      if (Peek().kind == TokenKind::kComma) {
        Next();
        continue;
      }
      if (Peek().kind == TokenKind::kRParen) {
        Next();
        return true;
      }
      if (crossed && StartsCall(Peek(), Peek(1))) return MissingParen(*call, open);
      const Token& t = Peek();
      if (t.kind == TokenKind::kSign || t.kind == TokenKind::kOther) {
        Error(t.pos,
              "expressions are not allowed; write each argument as one literal value, "
              "e.g. 0.3, \"palm\" or True");
      } else if (t.kind == TokenKind::kInvalid) {
        Error(t.pos, t.error);
      } else {
        Error(t.pos, "expected ',' or ')' after the argument, found " + Describe(t));
      }
      return false;
    }
  }

  bool MissingParen(const Call& call, const Token& open) {
    Error(open.pos, "missing ')' to close the call to " + call.name);
    return false;
  }

  bool ParseValue(CallValue* value) {
    const Token& t = Peek();
    value->pos = t.pos;
    switch (t.kind) {
      case TokenKind::kString:
        value->kind = CallValue::Kind::kString;
        value->text = Unescape(t.text);
        Next();
        return true;
      case TokenKind::kSign: {
        const Token& number = Peek(1);
        if (number.kind != TokenKind::kNumber) {
          Error(t.pos, "expected a number after " + Quoted(t.text));
          return false;
        }
        Next();
        Next();
        SetNumber(number, t.text == "-", value);
        return true;
      }
      case TokenKind::kNumber:
        Next();
        SetNumber(t, false, value);
        return true;
      case TokenKind::kName:
        if (Peek(1).kind == TokenKind::kLParen) {
          Error(t.pos,
                "nested calls are not allowed; each argument must be a literal such as "
                "\"palm\", 0.5 or True");
          return false;
        }
        value->text = std::string(t.text);
        if (t.text == "True" || t.text == "true" || t.text == "False" || t.text == "false") {
          value->kind = CallValue::Kind::kBool;
          value->number = (t.text[0] == 'T' || t.text[0] == 't') ? 1 : 0;
        } else if (t.text == "None") {
          value->kind = CallValue::Kind::kNone;
        } else {
          value->kind = CallValue::Kind::kBareName;
        }
        Next();
        return true;
      case TokenKind::kInvalid:
        Error(t.pos, t.error);
        return false;
      default:
        Error(t.pos, "expected an argument value (a quoted name, a number, True or False), found " +
                         Describe(t));
        return false;
    }
  }

  static void SetNumber(const Token& t, bool negative, CallValue* value) {
    value->kind = CallValue::Kind::kNumber;
    value->text.clear();
    if (negative) value->text.push_back('-');
    value->text.append(t.text.data(), t.text.size());
    value->number = std::strtod(std::string(t.text).c_str(), nullptr) * (negative ? -1 : 1);
    value->integer = t.text.find_first_of(".eE") == std::string_view::npos;
  }

  std::vector<Token> tokens_;
  size_t next_ = 0;
  int depth_ = 0;  // open parentheses of the statement being read
  std::vector<ProgramError>* errors_;
};

}  // namespace

ProgramBlock ExtractProgramBlock(std::string_view text) {
  size_t begin = std::string_view::npos;  // first byte after the opening fence line
  int first_line = 1;
  int line = 1;
  size_t at = 0;
  while (at <= text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const bool fence = TrimLeft(text.substr(at, end - at)).substr(0, 3) == "```";
    if (fence && begin == std::string_view::npos) {
      begin = std::min(end + 1, text.size());
      first_line = line + 1;
    } else if (fence) {
      return {text.substr(begin, at - begin), first_line};
    }
    if (end == text.size()) break;
    at = end + 1;
    ++line;
  }
  if (begin == std::string_view::npos) return {text, 1};
  return {text.substr(begin), first_line};
}

std::vector<Call> ParseCalls(const ProgramBlock& block, std::vector<ProgramError>* errors) {
  return CallParser(Lexer(block.text, block.first_line).Run(), errors).Run();
}

}  // namespace replan
