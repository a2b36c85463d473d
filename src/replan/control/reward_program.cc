#include "replan/control/reward_program.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "replan/common/strings.h"

namespace replan {
namespace {

// What an argument must be.
enum class ArgType { kPoint, kObject, kArticulation, kNumber, kIndex, kBool };

// Where a checked argument goes in the program.
enum class Slot { kA, kB, kValue, kPrimary, kIndex, kDuration };

// What a call does to the program.
enum class Role { kReset, kTerm, kSetPrimary, kExecute };

// An interval of allowed numbers.
struct Range {
  double lo = 0;
  double hi = 0;
  bool lo_open = false;  // true: lo itself is not allowed
  bool hi_open = false;  // true: hi itself is not allowed
};

constexpr Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }

struct ParamSpec {
  std::string_view name;
  ArgType type;
  Slot slot;
  bool required;
  std::optional<Range> range = std::nullopt;  // for numbers
  std::string_view unit = "";                 // "m", "s" or empty
  std::string_view default_text = "";         // shown in the signature of optional arguments
};

struct FunctionSpec {
  std::string_view name;
  Role role;
  TermKind kind;  // for Role::kTerm
  std::vector<ParamSpec> params;
};

const ParamSpec kPrimaryParam{
    "primary_reward", ArgType::kBool, Slot::kPrimary, false, std::nullopt, "", "False"};

// The one table of program functions. Add a function here and in docs/reward-api.md.
const std::vector<FunctionSpec>& Functions() {
  static const auto* const kFunctions = new std::vector<FunctionSpec>{
      {"reset_reward", Role::kReset, TermKind::kMinimizeDistance, {}},
      {"minimize_l2_distance_reward",
       Role::kTerm,
       TermKind::kMinimizeDistance,
       {{"a", ArgType::kPoint, Slot::kA, true},
        {"b", ArgType::kPoint, Slot::kB, true},
        kPrimaryParam}},
      {"maximize_l2_distance_reward",
       Role::kTerm,
       TermKind::kMaximizeDistance,
       {{"a", ArgType::kPoint, Slot::kA, true},
        {"b", ArgType::kPoint, Slot::kB, true},
        {"distance", ArgType::kNumber, Slot::kValue, false, OpenClosed(0, 2), "m", "None"},
        kPrimaryParam}},
      {"set_joint_fraction_reward",
       Role::kTerm,
       TermKind::kJointFraction,
       {{"joint", ArgType::kArticulation, Slot::kA, true},
        {"fraction", ArgType::kNumber, Slot::kValue, true, Closed(0, 1)},
        kPrimaryParam}},
      {"lift",
       Role::kTerm,
       TermKind::kLift,
       {{"obj", ArgType::kObject, Slot::kA, true},
        {"height", ArgType::kNumber, Slot::kValue, true, OpenClosed(0, 0.5), "m"},
        kPrimaryParam}},
      {"stack_reward",
       Role::kTerm,
       TermKind::kStack,
       {{"a", ArgType::kObject, Slot::kA, true},
        {"b", ArgType::kObject, Slot::kB, true},
        kPrimaryParam}},
      {"set_gripper_reward",
       Role::kTerm,
       TermKind::kGripper,
       {{"fraction", ArgType::kNumber, Slot::kValue, true, Closed(0, 1)}, kPrimaryParam}},
      {"set_primary_reward",
       Role::kSetPrimary,
       TermKind::kMinimizeDistance,
       {{"index", ArgType::kIndex, Slot::kIndex, true}}},
      {"execute_plan",
       Role::kExecute,
       TermKind::kMinimizeDistance,
       {{"duration", ArgType::kNumber, Slot::kDuration, false, OpenClosed(0, 120), "s", "None"}}},
  };
  return *kFunctions;
}

const FunctionSpec* FindFunction(std::string_view name) {
  for (const auto& f : Functions()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string FormatNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", x);
  return buffer;
}

// 'text', built by appending (GCC 12 warns falsely on "'" + std::string(...)).
std::string Quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '\'';
  out += text;
  out += '\'';
  return out;
}

// "(0, 2] m"
std::string DescribeRange(const Range& r, std::string_view unit) {
  std::string out = std::string(r.lo_open ? "(" : "[") + FormatNumber(r.lo) + ", " +
                    FormatNumber(r.hi) + (r.hi_open ? ")" : "]");
  if (!unit.empty()) out += " " + std::string(unit);
  return out;
}

bool InRange(double x, const Range& r) {
  const bool above = r.lo_open ? x > r.lo : x >= r.lo;
  const bool below = r.hi_open ? x < r.hi : x <= r.hi;
  return above && below;
}

// "minimize_l2_distance_reward(a, b, primary_reward=False)"
std::string Signature(const FunctionSpec& f) {
  std::string out = std::string(f.name) + "(";
  for (size_t i = 0; i < f.params.size(); ++i) {
    if (i) out += ", ";
    out += f.params[i].name;
    if (!f.params[i].required) out += "=" + std::string(f.params[i].default_text);
  }
  return out + ")";
}

std::string DescribeExpected(const ParamSpec& p) {
  switch (p.type) {
    case ArgType::kPoint:
      return "a quoted point name (\"palm\", an object or a part)";
    case ArgType::kObject:
      return "a quoted object name";
    case ArgType::kArticulation:
      return "a quoted joint name (an articulated object or one of its joints)";
    case ArgType::kNumber:
      return p.range ? "a number in " + DescribeRange(*p.range, p.unit) : "a number";
    case ArgType::kIndex:
      return "a term index (an integer, 0 for the first reward term)";
    case ArgType::kBool:
      return "True or False";
  }
  return "";
}

std::string DescribeGot(const CallValue& v) {
  switch (v.kind) {
    case CallValue::Kind::kString:
      return "the string \"" + v.text + "\"";
    case CallValue::Kind::kNumber:
      return "the number " + v.text;
    case CallValue::Kind::kBool:
      return v.number != 0 ? "True" : "False";
    case CallValue::Kind::kNone:
      return "None";
    case CallValue::Kind::kBareName:
      return "the unquoted name " + v.text + " (names need quotes: \"" + v.text + "\")";
  }
  return "";
}

int CommonSubsequence(std::string_view a, std::string_view b) {
  std::vector<int> prev(b.size() + 1, 0), cur(b.size() + 1, 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = a[i - 1] == b[j - 1] ? prev[j - 1] + 1 : std::max(prev[j], cur[j - 1]);
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// The up to 3 parts closest to a misspelled part name. Most characters in common ranks first:
// plain edit distance prefers a short unrelated part ("inside") to the one with a word left out
// ("left_handle" for "handel").
std::vector<std::string> ClosestParts(std::string_view name, std::vector<std::string> parts) {
  std::stable_sort(parts.begin(), parts.end(), [&](const std::string& x, const std::string& y) {
    const int cx = CommonSubsequence(name, x), cy = CommonSubsequence(name, y);
    if (cx != cy) return cx > cy;
    return EditDistance(name, x) < EditDistance(name, y);
  });
  if (parts.size() > 3) parts.resize(3);
  return parts;
}

bool Contains(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Where `primary` was requested for a term.
struct PrimaryMark {
  int term;
  SourcePos pos;
};

// Checks calls against the function table and the scene's names, building the program.
class Validator {
 public:
  Validator(const ProgramNames& names, std::vector<ProgramError>* errors)
      : names_(names), errors_(errors) {}

  // Checks every call in order, then the rules that span the whole program. `syntax_ok` false
  // means some statement could not be read at all.
  void Run(const std::vector<Call>& calls, SourcePos program_start, bool syntax_ok) {
    incomplete_ = !syntax_ok;
    for (size_t i = 0; i < calls.size(); ++i) CheckCall(calls[i], i);
    CheckProgram(program_start);
  }

  // The program built so far; meaningful only when no error was found.
  RewardProgram TakeProgram() { return std::move(program_); }

 private:
  void Error(SourcePos pos, std::string message) {
    errors_->push_back({pos.line, pos.column, std::move(message)});
  }

  void CheckCall(const Call& call, size_t index) {
    const FunctionSpec* f = FindFunction(call.name);
    if (!f) {
      incomplete_ = true;
      Error(call.pos, "unknown function " + Quote(call.name) +
                          "; valid functions (closest first): " +
                          JoinNames(ClosestNames(call.name, RewardFunctionNames(),
                                                 static_cast<int>(Functions().size()))));
      return;
    }
    if (after_execute_ && !reported_after_execute_) {
      Error(call.pos, "nothing may follow execute_plan(); move " + call.name +
                          " before execute_plan() or remove it");
      reported_after_execute_ = true;
    }
    if (f->role == Role::kReset && index != 0) {
      Error(call.pos,
            "reset_reward() is allowed only as the first call; move it to the top or "
            "remove it");
    }
    if (f->role == Role::kExecute) after_execute_ = true;

    const std::vector<const CallArg*> bound = Bind(call, *f);
    RewardTerm term;
    term.kind = f->kind;
    term.line = call.pos.line;
    std::optional<SourcePos> primary_pos;
    SourcePos b_pos;
    for (size_t p = 0; p < f->params.size(); ++p) {
      const ParamSpec& param = f->params[p];
      if (!bound[p]) {
        if (param.required) {
          Error(call.pos, call.name + " is missing the required argument " + Quote(param.name) +
                              " (" + DescribeExpected(param) + "); call it as " + Signature(*f));
        }
        continue;
      }
      const CallValue& v = bound[p]->value;
      if (v.kind == CallValue::Kind::kNone && !param.required) continue;
      if (!CheckValue(*f, param, v)) {
        if (param.slot == Slot::kPrimary || param.slot == Slot::kIndex) incomplete_ = true;
        continue;
      }
      switch (param.slot) {
        case Slot::kA:
          term.a = v.text;
          break;
        case Slot::kB:
          term.b = v.text;
          b_pos = v.pos;
          break;
        case Slot::kValue:
          term.value = v.number;
          term.has_value = true;
          break;
        case Slot::kPrimary:
          if (v.number != 0) primary_pos = v.pos;
          break;
        case Slot::kIndex:
          set_primary_.push_back({static_cast<int>(v.number), call.pos});
          break;
        case Slot::kDuration:
          program_.duration_s = v.number;
          break;
      }
    }
    if (f->role != Role::kTerm) return;
    if (!term.a.empty() && term.a == term.b) {
      Error(b_pos, call.name + " compares " + Quote(term.a) +
                       " with itself; a and b must name two different " +
                       (f->kind == TermKind::kStack ? "objects" : "points"));
    }
    const int term_index = static_cast<int>(program_.terms.size());
    if (primary_pos) primary_marks_.push_back({term_index, *primary_pos});
    if (program_.terms.empty()) first_term_pos_ = call.pos;
    program_.terms.push_back(std::move(term));
  }

  // Matches arguments to parameters; entry i is the argument for parameter i, or nullptr.
  std::vector<const CallArg*> Bind(const Call& call, const FunctionSpec& f) {
    std::vector<const CallArg*> bound(f.params.size(), nullptr);
    size_t positional = 0;
    bool reported_extra = false;
    for (const CallArg& arg : call.args) {
      size_t p = 0;
      if (arg.keyword.empty()) {
        p = positional++;
        if (p >= f.params.size()) {
          if (!reported_extra) {
            Error(arg.pos, call.name + " takes at most " + std::to_string(f.params.size()) +
                               " arguments, got " + std::to_string(CountPositional(call)) +
                               "; call it as " + Signature(f));
            reported_extra = true;
          }
          incomplete_ = true;
          continue;
        }
      } else {
        while (p < f.params.size() && f.params[p].name != arg.keyword) ++p;
        if (p == f.params.size()) {
          std::vector<std::string> valid;
          for (const auto& param : f.params) valid.emplace_back(param.name);
          incomplete_ = true;
          Error(arg.pos, "unknown argument " + Quote(arg.keyword) + " for " + call.name +
                             (valid.empty() ? "; it takes no arguments"
                                            : "; valid arguments: " + JoinNames(valid)) +
                             "; call it as " + Signature(f));
          continue;
        }
      }
      if (bound[p]) {
        Error(arg.pos, "argument " + Quote(f.params[p].name) + " of " + call.name +
                           " is given more than once");
        continue;
      }
      bound[p] = &arg;
    }
    return bound;
  }

  static size_t CountPositional(const Call& call) {
    return std::count_if(call.args.begin(), call.args.end(),
                         [](const CallArg& a) { return a.keyword.empty(); });
  }

  // Checks one value's type, range or name; records an error and returns false when it is bad.
  bool CheckValue(const FunctionSpec& f, const ParamSpec& p, const CallValue& v) {
    const auto wrong_type = [&] {
      Error(v.pos, "argument " + Quote(p.name) + " of " + std::string(f.name) + " must be " +
                       DescribeExpected(p) + ", got " + DescribeGot(v));
      return false;
    };
    switch (p.type) {
      case ArgType::kPoint:
      case ArgType::kObject:
      case ArgType::kArticulation:
        if (v.kind != CallValue::Kind::kString) return wrong_type();
        return CheckName(p.type, v);
      case ArgType::kNumber:
        if (v.kind != CallValue::Kind::kNumber) return wrong_type();
        if (p.range && !InRange(v.number, *p.range)) {
          Error(v.pos, std::string(p.name) + " " + v.text + " is out of range for " +
                           std::string(f.name) + "; expected a value in " +
                           DescribeRange(*p.range, p.unit));
          return false;
        }
        return true;
      case ArgType::kIndex:
        if (v.kind != CallValue::Kind::kNumber || v.number < 0 || v.number > 1e6 ||
            v.number != static_cast<int>(v.number)) {
          return wrong_type();
        }
        return true;
      case ArgType::kBool:
        if (v.kind != CallValue::Kind::kBool) return wrong_type();
        return true;
    }
    return false;
  }

  bool CheckName(ArgType type, const CallValue& v) {
    const std::vector<std::string>& valid = type == ArgType::kPoint          ? names_.points
                                            : type == ArgType::kArticulation ? names_.articulations
                                                                             : names_.objects;
    if (Contains(valid, v.text)) return true;
    std::string what = type == ArgType::kArticulation ? "joint" : "object";
    std::vector<std::string> parts;
    if (type == ArgType::kPoint) {
      // "<object>_<typo>" means a part of that object: suggest its parts, not the object.
      what = "object or part";
      std::string_view owner;
      for (const auto& object : names_.objects) {
        if (v.text.size() > object.size() + 1 && v.text.compare(0, object.size(), object) == 0 &&
            v.text[object.size()] == '_' && object.size() > owner.size()) {
          owner = object;
        }
      }
      if (!owner.empty()) {
        what = "part";
        for (const auto& point : valid) {
          if (point.size() > owner.size() + 1 && point.compare(0, owner.size(), owner) == 0 &&
              point[owner.size()] == '_') {
            parts.push_back(point);
          }
        }
      }
    }
    std::string message = "unknown " + what + " " + Quote(v.text);
    if (type == ArgType::kObject && Contains(names_.points, v.text)) {
      message += " (it is a part or the gripper point; this argument takes a whole object)";
    }
    if (valid.empty()) {
      message += "; this scene has no valid names of this kind";
    } else {
      message +=
          "; closest valid names: " +
          JoinNames(parts.empty() ? ClosestNames(v.text, valid, 3) : ClosestParts(v.text, parts));
    }
    Error(v.pos, std::move(message));
    return false;
  }

  // The rules that span the program: at least one term, exactly one primary term.
  void CheckProgram(SourcePos program_start) {
    const int count = static_cast<int>(program_.terms.size());
    if (count == 0) {
      if (incomplete_) return;
      Error(program_start,
            "the program has no reward terms; add at least one, e.g. "
            "minimize_l2_distance_reward(\"palm\", \"yellow_cube\", "
            "primary_reward=True)");
      return;
    }
    std::vector<PrimaryMark> marks = primary_marks_;
    for (const PrimaryMark& mark : set_primary_) {
      if (mark.term >= count) {
        Error(mark.pos, "set_primary_reward(" + std::to_string(mark.term) +
                            "): no such term; the program has " + std::to_string(count) +
                            " reward term" + (count == 1 ? "" : "s") + ", numbered 0 to " +
                            std::to_string(count - 1) + " in order");
        continue;
      }
      marks.push_back(mark);
    }
    std::stable_sort(marks.begin(), marks.end(), [](const PrimaryMark& x, const PrimaryMark& y) {
      return std::pair(x.pos.line, x.pos.column) < std::pair(y.pos.line, y.pos.column);
    });
    std::vector<PrimaryMark> distinct;
    for (const PrimaryMark& mark : marks) {
      const bool seen = std::any_of(distinct.begin(), distinct.end(),
                                    [&](const PrimaryMark& d) { return d.term == mark.term; });
      if (!seen) distinct.push_back(mark);
    }
    if (distinct.empty()) {
      if (!incomplete_ && set_primary_.empty()) {
        Error(first_term_pos_,
              "no primary term; exactly one term must have primary_reward=True: "
              "the term whose completion means the subtask is done");
      }
      return;
    }
    if (distinct.size() > 1) {
      std::string which;
      for (size_t i = 0; i < distinct.size(); ++i) {
        const int t = distinct[i].term;
        which += (i ? ", " : "") + std::string("term ") + std::to_string(t) + " (" +
                 std::string(TermFunctionName(program_.terms[t].kind)) + ", line " +
                 std::to_string(program_.terms[t].line) + ")";
      }
      Error(distinct[1].pos, "several primary terms: " + which +
                                 "; exactly one term must have primary_reward=True, keep it on "
                                 "the term whose completion means the subtask is done");
      return;
    }
    program_.primary_index = distinct[0].term;
    program_.terms[distinct[0].term].primary = true;
  }

  const ProgramNames& names_;
  std::vector<ProgramError>* errors_;
  RewardProgram program_;
  bool after_execute_ = false;
  bool reported_after_execute_ = false;
  // A call was not fully understood, so a missing term or primary may be a consequence.
  bool incomplete_ = false;
  SourcePos first_term_pos_;
  std::vector<PrimaryMark> primary_marks_;  // from primary_reward=True
  std::vector<PrimaryMark> set_primary_;    // from set_primary_reward(index)
};

}  // namespace

ParseResult::ParseResult(RewardProgram program) : value_(std::move(program)) {}

ParseResult::ParseResult(std::vector<ProgramError> errors) : value_(std::move(errors)) {
  if (std::get<std::vector<ProgramError>>(value_).empty()) {
    throw std::invalid_argument("ParseResult: a failed result needs at least one error");
  }
}

const RewardProgram& ParseResult::program() const {
  if (!ok()) throw std::logic_error("reward program has errors:\n" + FormatProgramErrors(errors()));
  return std::get<RewardProgram>(value_);
}

RewardProgram ParseResult::TakeProgram() && {
  if (!ok()) throw std::logic_error("reward program has errors:\n" + FormatProgramErrors(errors()));
  return std::move(std::get<RewardProgram>(value_));
}

const std::vector<ProgramError>& ParseResult::errors() const {
  static const auto* const kNone = new std::vector<ProgramError>();
  return ok() ? *kNone : std::get<std::vector<ProgramError>>(value_);
}

ParseResult ParseRewardProgram(std::string_view text, const ProgramNames& names) {
  std::vector<ProgramError> errors;
  const ProgramBlock block = ExtractProgramBlock(text);
  const std::vector<Call> calls = ParseCalls(block, &errors);
  Validator validator(names, &errors);
  validator.Run(calls, {block.first_line, 1}, errors.empty());
  if (!errors.empty()) {
    std::stable_sort(errors.begin(), errors.end(),
                     [](const ProgramError& x, const ProgramError& y) {
                       return std::pair(x.line, x.column) < std::pair(y.line, y.column);
                     });
    return ParseResult(std::move(errors));
  }
  RewardProgram program = validator.TakeProgram();
  program.source = std::string(text);
  return ParseResult(std::move(program));
}

std::string FormatProgramErrors(const std::vector<ProgramError>& errors) {
  std::string out;
  for (const ProgramError& e : errors) {
    out += "line " + std::to_string(e.line) + ", column " + std::to_string(e.column) + ": " +
           e.message + "\n";
  }
  return out;
}

std::string_view TermFunctionName(TermKind kind) {
  for (const auto& f : Functions()) {
    if (f.role == Role::kTerm && f.kind == kind) return f.name;
  }
  return "";
}

std::vector<std::string> RewardFunctionNames() {
  std::vector<std::string> out;
  for (const auto& f : Functions()) out.emplace_back(f.name);
  return out;
}

}  // namespace replan
