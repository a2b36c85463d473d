#include "replan/agent/roles.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "replan/agent/grounding.h"

namespace replan {

std::string FormatObjectList(const std::vector<ObjectEntry>& objects) {
  std::ostringstream out;
  for (const auto& o : objects) {
    out << "- " << o.name;
    std::string kind = o.colour.empty() ? o.category : o.colour + " " + o.category;
    if (!kind.empty()) out << " (" << kind << ")";
    if (!o.description.empty()) out << ": " << o.description;
    if (!o.parts.empty()) out << "; parts: " << fmt::format("{}", fmt::join(o.parts, ", "));
    if (!o.joints.empty()) out << "; joints: " << fmt::format("{}", fmt::join(o.joints, ", "));
    out << "\n";
  }
  return out.str();
}

std::string FormatTried(const std::vector<Attempt>& attempts) {
  std::string out;
  for (size_t i = 0; i < attempts.size(); ++i) {
    const Attempt& a = attempts[i];
    out += fmt::format("{}. program:\n{}\n   result: {}: {}\n", i + 1,
                       a.program.empty() ? "(none)" : a.program,
                       a.success ? "succeeded" : "FAILED", a.summary);
  }
  return out.empty() ? "none\n" : out;
}

std::vector<Attempt> Knowledge::AttemptsAt(const std::string& subtask) const {
  std::vector<Attempt> out;
  for (const auto& a : attempts) {
    if (a.subtask == subtask) out.push_back(a);
  }
  return out;
}

std::string Knowledge::LastReport(const std::string& subtask) const {
  int own = -1;
  for (int i = static_cast<int>(attempts.size()) - 1; i >= 0; --i) {
    if (attempts[i].subtask == subtask) {
      own = i;
      break;
    }
  }
  std::string out = own >= 0
                        ? attempts[own].summary
                        : "no motion of its own: a plan for it ran to its end and it is not seen achieved";
  // Motions of the steps it was replanned into ran after its own: the pictures show the state
  // the latest of them left, so it is named too.
  if (own >= 0 && own < static_cast<int>(attempts.size()) - 1) {
    const Attempt& latest = attempts.back();
    out += fmt::format("; the latest motion since, for \"{}\" (depth {}), {}: {}", latest.subtask,
                       latest.depth, latest.success ? "succeeded" : "FAILED", latest.summary);
  }
  return out;
}

std::string Knowledge::SeenText() const {
  if (seen_objects.empty()) return "(not listed)";
  std::vector<std::string> out;
  for (const auto& name : seen_objects) {
    const bool listed = std::any_of(objects.begin(), objects.end(),
                                    [&](const ObjectEntry& o) { return o.name == name; }) ||
                        GroundSeenName(name, objects).has_value();
    out.push_back(listed ? name : name + " (matches no object in the list)");
  }
  return fmt::format("{}", fmt::join(out, ", "));
}

std::string Knowledge::HistoryText() const {
  std::ostringstream out;
  for (const auto& a : attempts) {
    out << fmt::format("- attempt (depth {}): \"{}\" {}: {}\n", a.depth, a.subtask,
                       a.success ? "succeeded" : "FAILED", a.summary);
  }
  for (const auto& d : diagnoses) {
    if (d.inconclusive) {
      out << fmt::format("- the diagnosis of why \"{}\" failed is inconclusive (it names no single "
                         "cause): {}\n", d.subtask, d.reason);
    }
    for (const auto& answer : d.answers) {
      out << fmt::format("- why \"{}\" failed: Q: {} A: {} ({} of {} views agree)\n", d.subtask,
                         answer.question, answer.answer, answer.agreeing_variants,
                         answer.variants);
    }
  }
  for (const auto& n : notes) out << "- note: " << n << "\n";
  std::string text = out.str();
  return text.empty() ? "none yet\n" : text;
}

namespace {

// "The Blue  mug" -> "blue_mug".
std::string NormaliseName(const std::string& text) {
  std::string out;
  for (const std::string& w : LowerCaseWords(text)) {
    if (w == "the" || w == "a" || w == "an") continue;
    out += (out.empty() ? "" : "_") + w;
  }
  return out;
}

}  // namespace

std::vector<std::string> UnknownObjects(const std::vector<std::string>& mentioned,
                                        const std::vector<ObjectEntry>& objects) {
  std::set<std::string> known = {"palm", "robot", "gripper", "arm", "table", "floor"};
  for (const auto& o : objects) {
    known.insert(o.name);
    for (const auto& p : o.parts) {
      known.insert(p);
      // "right_handle" and "handle" for "wooden_cabinet_right_handle".
      if (p.rfind(o.name + "_", 0) == 0) known.insert(p.substr(o.name.size() + 1));
      known.insert(p.substr(p.rfind('_') + 1));
    }
    for (const auto& j : o.joints) known.insert(j);
    if (!o.category.empty()) {
      known.insert(NormaliseName(o.category));
      if (!o.colour.empty()) known.insert(NormaliseName(o.colour + " " + o.category));
    }
  }
  std::vector<std::string> unknown;
  for (const auto& m : mentioned) {
    std::string name = NormaliseName(m);
    if (name.empty() || known.count(name) || GroundName(m, objects)) continue;
    // Plural ("handles") and "<object> door"-style parts of a known object are fine.
    if (name.size() > 1 && name.back() == 's' && known.count(name.substr(0, name.size() - 1))) {
      continue;
    }
    bool part_of_known = std::any_of(objects.begin(), objects.end(), [&](const ObjectEntry& o) {
      return name.rfind(o.name + "_", 0) == 0;
    });
    if (!part_of_known) unknown.push_back(m);
  }
  return unknown;
}

}  // namespace replan
