// Grounds the names a model writes ("red bar", "the kettle's handle") to the scene's catalogue
// names, from what the catalogue declares about each object (name, category, colour,
// description, parts, joints) and the general lexicon of interchangeable household nouns in the
// knowledge folder (lexicon.h) — never from tables about a particular scene.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "replan/agent/roles.h"

namespace replan {

// The lower-case alphanumeric words of `text`: "The Red-block's" -> the, red, block, s.
std::vector<std::string> LowerCaseWords(const std::string& text);

// The catalogue name `phrase` most likely means: an object, one of its parts or one of its
// joints. Every word of the phrase has to fit the candidate (its name, category, colour,
// description or part words, or a lexicon synonym of one) and name its kind; nothing when no
// candidate fits, or when two fit equally well.
std::optional<std::string> GroundName(const std::string& phrase,
                                      const std::vector<ObjectEntry>& objects);

// GroundName for a name a vision model listed: when the whole phrase names nothing, its head
// without a note on where the thing is or how it looks ("green apple inside the microwave",
// "blue kettle (partly hidden)"). Not for program literals, where such a phrase means a place.
std::optional<std::string> GroundSeenName(const std::string& phrase,
                                          const std::vector<ObjectEntry>& objects);

struct GroundedProgram {
  std::string text;                           // the program with grounded names substituted
  std::map<std::string, std::string> names;  // each substituted literal -> its catalogue name
};

// Replaces every quoted string literal of a reward program that is not already one of
// `valid` with its grounding, when it has one; other literals are left for the parser to report.
GroundedProgram GroundProgramNames(const std::string& program,
                                   const std::vector<ObjectEntry>& objects,
                                   const std::vector<std::string>& valid);

}  // namespace replan
