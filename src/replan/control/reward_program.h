// Reward programs: the short lists of reward calls a language model writes for the motion
// controller (docs/reward-api.md), parsed without executing anything and checked against the
// scene's names. A program either validates completely or yields every error found, each with
// its line and column and a message the model can act on.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "replan/control/reward_syntax.h"

namespace replan {

// The names a program may use, taken from the scene's catalogue.
struct ProgramNames {
  std::vector<std::string> points;         // "palm", every object and every part
  std::vector<std::string> articulations;  // joints, plus each articulated object's own name
  std::vector<std::string> objects;        // whole objects (lift, stack_reward)
};

// What a reward term asks of the motion controller.
enum class TermKind {
  kMinimizeDistance,  // bring point a to point b
  kMaximizeDistance,  // push point a away from point b
  kJointFraction,     // drive joint a to a fraction of its range
  kLift,              // lift object a by a height
  kStack,             // put object a on top of object b
  kGripper,           // open the gripper to a fraction (0 closed, 1 open)
};

// One cost term, as the program wrote it.
struct RewardTerm {
  TermKind kind = TermKind::kMinimizeDistance;
  std::string a;           // first point, the joint or the object; empty for kGripper
  std::string b;           // second point or object for distance and stack terms; else empty
  double value = 0;        // distance (m), joint or gripper fraction, or lift height (m)
  bool has_value = false;  // false when a kMaximizeDistance distance was left unset
  bool primary = false;    // the term whose cost decides when the subtask is done
  int line = 0;            // line of the call in RewardProgram::source
};

// A validated program: at least one term, exactly one of them primary.
struct RewardProgram {
  std::vector<RewardTerm> terms;
  int primary_index = -1;            // index into terms of the primary term
  std::optional<double> duration_s;  // execute_plan's duration, when given
  std::string source;                // the text as given to the parser; lines refer to it
};

// Either a validated program or the errors that kept it from being one; never both.
class ParseResult {
 public:
  // A successful result.
  explicit ParseResult(RewardProgram program);
  // A failed result; `errors` must not be empty (std::invalid_argument otherwise).
  explicit ParseResult(std::vector<ProgramError> errors);

  // True when the program validated.
  bool ok() const { return std::holds_alternative<RewardProgram>(value_); }
  // Same as ok().
  explicit operator bool() const { return ok(); }
  // The program; throws std::logic_error when the result holds errors.
  const RewardProgram& program() const;
  // Moves the program out; throws std::logic_error when the result holds errors.
  RewardProgram TakeProgram() &&;
  // The errors in text order; empty when ok().
  const std::vector<ProgramError>& errors() const;

 private:
  std::variant<RewardProgram, std::vector<ProgramError>> value_;
};

// Parses and validates a reward program. `text` may be a whole reply: when it holds a Markdown
// code fence, only the first fenced block is read, and positions still refer to `text`.
ParseResult ParseRewardProgram(std::string_view text, const ProgramNames& names);

// "line 3, column 30: unknown part ...", one error per line, for feeding back to the model.
std::string FormatProgramErrors(const std::vector<ProgramError>& errors);

// The program function that makes a term of this kind, e.g. "lift".
std::string_view TermFunctionName(TermKind kind);

// Every function a program may call, in table order.
std::vector<std::string> RewardFunctionNames();

}  // namespace replan
