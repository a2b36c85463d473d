// Syntax of reward programs: finds the program in a model's reply and reads it into a list of
// calls with literal arguments. Nothing is ever executed. This layer knows no reward function;
// reward_program.h checks the calls against the function table and the scene's names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace replan {

// A position in the text given to the parser; line and column are 1-based, columns count bytes.
struct SourcePos {
  int line = 1;
  int column = 1;
};

// A problem found in a program, at the place a reader should look.
struct ProgramError {
  int line = 1;
  int column = 1;
  std::string message;  // what is wrong and how to fix it
};

// A literal argument value as written.
struct CallValue {
  enum class Kind { kString, kNumber, kBool, kNone, kBareName };
  Kind kind = Kind::kNone;
  std::string text;      // string contents (unescaped), the bare name, or the number's literal
  double number = 0;     // kNumber: the value; kBool: 1 for True, 0 for False
  bool integer = false;  // kNumber written without a '.' or an exponent
  SourcePos pos;
};

// One argument of a call, positional (empty keyword) or keyword.
struct CallArg {
  std::string keyword;  // empty for a positional argument
  SourcePos pos;        // of the keyword, or of the value for a positional argument
  CallValue value;
};

// One call statement, `name(args)`.
struct Call {
  std::string name;
  SourcePos pos;  // of the function name
  std::vector<CallArg> args;
};

// The part of a text that holds the program.
struct ProgramBlock {
  std::string_view text;  // a view into the text given to ExtractProgramBlock
  int first_line = 1;     // line of `text`'s first character in the whole text
};

// The first Markdown code block (``` or ```python fences) of a reply, or the whole text when it
// has no fence. An unclosed fence runs to the end of the text.
ProgramBlock ExtractProgramBlock(std::string_view text);

// Reads the calls of a program block. Syntax errors are appended to `errors`; reading resumes at
// the next statement, so one run reports every bad line.
std::vector<Call> ParseCalls(const ProgramBlock& block, std::vector<ProgramError>* errors);

}  // namespace replan
