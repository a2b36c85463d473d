#include "replan/control/reward_program.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "replan/common/strings.h"
#include "replan/control/reward_functions.h"

namespace replan {
namespace {

using Type = RewardParam::Type;
using Slot = RewardParam::Slot;
using Role = RewardFunction::Role;

// 'text', built by appending (GCC 12 warns falsely on "'" + std::string(...)).
std::string Quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '\'';
  out += text;
  out += '\'';
  return out;
}

std::string DescribeExpected(const RewardParam& p) {
  switch (p.type) {
    case Type::kPoint:
      return "a quoted point name (\"palm\", an object or a part)";
    case Type::kObject:
      return "a quoted object name";
    case Type::kArticulation:
      return "a quoted joint name (an articulated object or one of its joints)";
    case Type::kNumber:
      return p.range ? "a number in " + p.range->ToString(p.unit) : "a number";
    case Type::kIndex:
      return "a term index (an integer, 0 for the first reward term)";
    case Type::kBool:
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
    const RewardFunction* f = FindRewardFunction(call.name);
    if (!f) {
      incomplete_ = true;
      Error(call.pos, "unknown function " + Quote(call.name) +
                          "; valid functions (closest first): " +
                          JoinNames(ClosestNames(call.name, RewardFunctionNames(),
                                                 static_cast<int>(RewardFunctions().size()))));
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

    CallTerm made = ApplyArguments(call, *f, Bind(call, *f));
    if (f->role != Role::kTerm) return;
    RewardTerm& term = made.term;
    if (!term.a.empty() && term.a == term.b) {
      Error(made.b_pos, call.name + " compares " + Quote(term.a) +
                            " with itself; a and b must name two different " +
                            (f->kind == TermKind::kStack ? "objects" : "points"));
    }
    const int term_index = static_cast<int>(program_.terms.size());
    if (made.primary_pos) primary_marks_.push_back({term_index, *made.primary_pos});
    if (program_.terms.empty()) first_term_pos_ = call.pos;
    program_.terms.push_back(std::move(term));
  }

  // What a call's arguments make: a term (for term calls) and where its parts were written.
  struct CallTerm {
    RewardTerm term;
    std::optional<SourcePos> primary_pos;  // of primary_reward=True, when given
    SourcePos b_pos;                       // of argument b
  };

  // Checks each bound argument and puts its value in its slot; reports missing arguments.
  CallTerm ApplyArguments(const Call& call, const RewardFunction& f,
                          const std::vector<const CallArg*>& bound) {
    CallTerm out;
    out.term.kind = f.kind;
    out.term.line = call.pos.line;
    for (size_t p = 0; p < f.params.size(); ++p) {
      const RewardParam& param = f.params[p];
      if (!bound[p]) {
        if (param.required) {
          Error(call.pos, call.name + " is missing the required argument " + Quote(param.name) +
                              " (" + DescribeExpected(param) + "); call it as " + Signature(f));
        }
        continue;
      }
      const CallValue& v = bound[p]->value;
      if (v.kind == CallValue::Kind::kNone && !param.required) continue;
      if (!CheckValue(f, param, v)) {
        if (param.slot == Slot::kPrimary || param.slot == Slot::kIndex) incomplete_ = true;
        continue;
      }
      switch (param.slot) {
        case Slot::kA:
          out.term.a = v.text;
          break;
        case Slot::kB:
          out.term.b = v.text;
          out.b_pos = v.pos;
          break;
        case Slot::kValue:
          out.term.value = v.number;
          out.term.has_value = true;
          break;
        case Slot::kPrimary:
          if (v.number != 0) out.primary_pos = v.pos;
          break;
        case Slot::kIndex:
          set_primary_.push_back({static_cast<int>(v.number), call.pos});
          break;
        case Slot::kDuration:
          program_.duration_s = v.number;
          break;
      }
    }
    return out;
  }

  // Matches arguments to parameters; entry i is the argument for parameter i, or nullptr.
  std::vector<const CallArg*> Bind(const Call& call, const RewardFunction& f) {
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
  bool CheckValue(const RewardFunction& f, const RewardParam& p, const CallValue& v) {
    const auto wrong_type = [&] {
      Error(v.pos, "argument " + Quote(p.name) + " of " + std::string(f.name) + " must be " +
                       DescribeExpected(p) + ", got " + DescribeGot(v));
      return false;
    };
    switch (p.type) {
      case Type::kPoint:
      case Type::kObject:
      case Type::kArticulation:
        if (v.kind != CallValue::Kind::kString) return wrong_type();
        return CheckName(p.type, v);
      case Type::kNumber:
        if (v.kind != CallValue::Kind::kNumber) return wrong_type();
        if (p.range && !p.range->Contains(v.number)) {
          Error(v.pos, std::string(p.name) + " " + v.text + " is out of range for " +
                           std::string(f.name) + "; expected a value in " +
                           p.range->ToString(p.unit));
          return false;
        }
        return true;
      case Type::kIndex:
        if (v.kind != CallValue::Kind::kNumber || v.number < 0 || v.number > 1e6 ||
            v.number != static_cast<int>(v.number)) {
          return wrong_type();
        }
        return true;
      case Type::kBool:
        if (v.kind != CallValue::Kind::kBool) return wrong_type();
        return true;
    }
    return false;
  }

  bool CheckName(Type type, const CallValue& v) {
    const std::vector<std::string>& valid = type == Type::kPoint          ? names_.points
                                            : type == Type::kArticulation ? names_.articulations
                                                                          : names_.objects;
    if (Contains(valid, v.text)) return true;
    std::string what = type == Type::kArticulation ? "joint" : "object";
    std::vector<std::string> parts;
    if (type == Type::kPoint) {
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
    if (type == Type::kObject && Contains(names_.points, v.text)) {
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
            "minimize_l2_distance_reward(\"palm\", \"blue_mug\", "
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

}  // namespace replan
