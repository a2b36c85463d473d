#include "replan/agent/grounding.h"

#include "replan/agent/lexicon.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace replan {
namespace {

using WordSet = std::set<std::string>;

const WordSet& StopWords() {
  static const WordSet words = {"the", "a",   "an",   "of",  "on",   "in", "its", "s",
                                "to",  "with", "that", "this", "from", "at", "by",  "and"};
  return words;
}

const WordSet& Colours() { return Lexicon::Default().colours; }

// Groups of interchangeable household nouns (the knowledge folder's); a word stands for every
// word of its groups.
const std::vector<WordSet>& Groups() { return Lexicon::Default().groups; }

std::string Stem(const std::string& w) {
  if (w.size() > 3 && w.back() == 's' && w[w.size() - 2] != 's') return w.substr(0, w.size() - 1);
  return w;
}

// Lower-case words of a phrase or a snake_case name, without stop words, stemmed.
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  for (const std::string& w : LowerCaseWords(text)) {
    if (!StopWords().count(w)) words.push_back(Stem(w));
  }
  return words;
}

WordSet WordSetOf(const std::string& text) {
  std::vector<std::string> w = Words(text);
  return WordSet(w.begin(), w.end());
}

WordSet Synonyms(const std::string& word) {
  WordSet out = {word};
  for (const auto& group : Groups()) {
    if (group.count(word)) out.insert(group.begin(), group.end());
  }
  return out;
}

bool Intersects(const WordSet& a, const WordSet& b) {
  return std::any_of(a.begin(), a.end(), [&](const std::string& w) { return b.count(w) > 0; });
}

struct Candidate {
  std::string name;
  const ObjectEntry* object;
  WordSet sub;  // words of the part or joint ("right", "handle"); empty for the object itself
};

// How well the phrase's words describe the candidate, or nothing when they cannot mean it.
std::optional<double> Score(const std::vector<std::string>& phrase, const Candidate& c) {
  const ObjectEntry& o = *c.object;
  WordSet nouns = WordSetOf(o.name);
  for (const auto& w : WordSetOf(o.category)) nouns.insert(w);
  const WordSet colour = WordSetOf(o.colour);
  const WordSet description = WordSetOf(o.description);
  // A part word that repeats the object's name ("red_lever_lever") says nothing more.
  WordSet sub_words;
  for (const auto& w : c.sub) {
    if (!nouns.count(w)) sub_words.insert(w);
  }
  if (!c.sub.empty() && sub_words.empty()) return std::nullopt;
  // Words the catalogue uses score above their synonyms ("cube" means the cube, not a block).
  double sub = 0, noun = 0;
  int sub_hits = 0, noun_hits = 0, colours = 0, described = 0;
  for (const auto& w : phrase) {
    if (Colours().count(w)) {
      if (colour.count(w) || (colour.empty() && description.count(w))) {
        ++colours;
        continue;
      }
      return std::nullopt;  // "red" cannot mean a brown cabinet
    }
    const WordSet syn = Synonyms(w);
    if (Intersects(syn, sub_words)) {
      sub += sub_words.count(w) ? 4 : 3;
      ++sub_hits;
    } else if (Intersects(syn, nouns)) {
      noun += nouns.count(w) ? 3 : 2;
      ++noun_hits;
    } else if (Intersects(syn, description)) {
      ++described;
    } else {
      return std::nullopt;  // a word that fits nothing: a typo or another thing; the model fixes it
    }
  }
  // The phrase has to name the kind of thing: the part for a part, the object for an object.
  if (c.sub.empty() ? noun_hits == 0 : sub_hits == 0) return std::nullopt;
  const int unnamed_sub = static_cast<int>(sub_words.size()) - sub_hits;
  return sub + noun + 2.0 * colours + described - 0.5 * unnamed_sub;
}

}  // namespace

std::vector<std::string> LowerCaseWords(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      word += static_cast<char>(std::tolower(u));
    } else if (!word.empty()) {
      words.push_back(std::move(word));
      word.clear();
    }
  }
  if (!word.empty()) words.push_back(std::move(word));
  return words;
}

namespace {

// The words of `phrase` (as Words() gives them) without what it says about where the thing is
// or how it looks now: text in parentheses is dropped and the phrase is cut at the first word
// that starts such a clause ("green apple inside the microwave" -> green, apple; "microwave with
// its door open" -> microwave). Empty when nothing is left or nothing was cut.
std::vector<std::string> HeadWords(const std::string& phrase) {
  static const WordSet clause = {"inside", "in",     "into",   "on",      "onto",    "under",
                                 "beneath", "behind", "beside", "next",    "near",    "against",
                                 "with",   "lying",  "standing", "sitting", "hanging", "leaning",
                                 "at",     "by",     "between", "above",   "below",   "mostly",
                                 "partly", "half",   "now",    "still",   "where",   "which",
                                 "that",   "seen",   "visible", "hidden",  "through", "across"};
  std::string plain;
  int depth = 0;
  for (const char c : phrase) {
    if (c == '(' || c == '[') ++depth;
    if (depth == 0) plain += c;
    if ((c == ')' || c == ']') && depth > 0) --depth;
  }
  bool cut = plain.size() != phrase.size();
  std::vector<std::string> head;
  bool first = true;
  for (const std::string& w : LowerCaseWords(plain)) {
    if (!first && clause.count(w)) {
      cut = true;
      break;
    }
    first = false;
    if (!StopWords().count(w)) head.push_back(Stem(w));
  }
  if (!cut) head.clear();
  return head;
}

std::optional<std::string> GroundWords(const std::vector<std::string>& words,
                                       const std::vector<ObjectEntry>& objects);

}  // namespace

std::optional<std::string> GroundName(const std::string& phrase,
                                      const std::vector<ObjectEntry>& objects) {
  return GroundWords(Words(phrase), objects);
}

std::optional<std::string> GroundSeenName(const std::string& phrase,
                                          const std::vector<ObjectEntry>& objects) {
  if (auto full = GroundName(phrase, objects)) return full;
  const std::vector<std::string> head = HeadWords(phrase);
  if (head.empty()) return std::nullopt;
  return GroundWords(head, objects);
}

namespace {

std::optional<std::string> GroundWords(const std::vector<std::string>& words,
                                       const std::vector<ObjectEntry>& objects) {
  if (words.empty()) return std::nullopt;
  static const WordSet hand = {"gripper", "hand", "palm", "end", "effector", "robot", "finger"};
  if (std::all_of(words.begin(), words.end(), [](const std::string& w) { return hand.count(w); })) {
    return std::string("palm");
  }
  std::vector<Candidate> candidates;
  for (const auto& o : objects) {
    candidates.push_back({o.name, &o, {}});
    auto add_sub = [&](const std::string& full) {
      const std::string prefix = o.name + "_";
      const std::string rest = full.rfind(prefix, 0) == 0 ? full.substr(prefix.size()) : full;
      candidates.push_back({full, &o, WordSetOf(rest)});
    };
    for (const auto& p : o.parts) add_sub(p);
    for (const auto& j : o.joints) add_sub(j);
  }
  std::vector<std::pair<double, std::string>> scored;
  for (const auto& c : candidates) {
    if (std::optional<double> s = Score(words, c)) scored.emplace_back(*s, c.name);
  }
  if (scored.empty()) return std::nullopt;
  std::sort(scored.begin(), scored.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  if (scored.size() > 1 && scored[1].first >= scored[0].first) return std::nullopt;  // a tie
  return scored[0].second;
}

}  // namespace

GroundedProgram GroundProgramNames(const std::string& program,
                                   const std::vector<ObjectEntry>& objects,
                                   const std::vector<std::string>& valid) {
  GroundedProgram out;
  const std::string& s = program;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '#') {  // a comment runs to the end of the line
      const size_t end = s.find('\n', i);
      const size_t stop = end == std::string::npos ? s.size() : end;
      out.text.append(s, i, stop - i);
      i = stop;
      continue;
    }
    if (c != '"' && c != '\'') {
      out.text += c;
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < s.size() && s[j] != c && s[j] != '\n') j += s[j] == '\\' ? 2 : 1;
    if (j >= s.size() || s[j] != c) {  // unterminated: the parser reports it
      out.text.append(s, i, std::string::npos);
      break;
    }
    const std::string literal = s.substr(i + 1, j - i - 1);
    std::string replacement = literal;
    if (std::find(valid.begin(), valid.end(), literal) == valid.end()) {
      if (auto grounded = GroundName(literal, objects);
          grounded && std::find(valid.begin(), valid.end(), *grounded) != valid.end()) {
        replacement = *grounded;
        out.names[literal] = *grounded;
      }
    }
    out.text += c;
    out.text += replacement;
    out.text += c;
    i = j + 1;
  }
  return out;
}

}  // namespace replan
