// Prompt templates: Markdown files in prompts/ (docs/prompts.md) with a "## system" and a
// "## user" section and {{placeholders}}. Anything before "## system" documents the prompt and is
// not sent.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace replan {

struct PromptTemplate {
  std::string file;    // as shown in traces, e.g. "prompts/planner.md"
  std::string system;  // the system section, placeholders unfilled
  std::string user;    // the user section, placeholders unfilled
};

// Folder holding the templates: $REPLAN_PROMPTS when set, else <source dir>/prompts.
std::filesystem::path PromptDir();
// Loads prompts/<name>.md from PromptDir(). Throws InputError naming the file when it is missing
// or has no "## user" section.
PromptTemplate LoadPrompt(const std::string& name);
// Parses template text (`file` names it in messages).
PromptTemplate ParsePrompt(const std::string& text, const std::string& file);
// Replaces every {{name}} by values[name]. Throws std::logic_error naming the placeholder and the
// file when a value is missing (a bug in the caller, not the model's fault).
std::string FillPrompt(const std::string& text, const std::map<std::string, std::string>& values,
                       const std::string& file);

}  // namespace replan
