#include "replan/reasoner/catalogue.h"

#include <algorithm>
#include <cctype>

namespace replan::reasoner {

std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!word.empty()) {
      out.push_back(word);
      word.clear();
    }
  }
  if (!word.empty()) out.push_back(word);
  return out;
}

Catalogue::Catalogue(std::vector<ObjectEntry> objects, const KnowledgeBase& kb)
    : objects_(std::move(objects)), kb_(kb) {
  for (const auto& o : objects_) {
    for (size_t i = 0; i < o.joints.size(); ++i) {
      ArticulationInfo a;
      a.name = o.joints[i];
      a.object = o.name;
      a.kind = i < o.joint_kinds.size() ? o.joint_kinds[i] : "hinge";
      a.closed = i < o.joint_closed.size() ? o.joint_closed[i] : 0.0;
      a.open = i < o.joint_open.size() ? o.joint_open[i] : (a.kind == "slide" ? 0.4 : 1.5);
      articulations_.push_back(a);
    }
  }
}

const ObjectEntry* Catalogue::Find(const std::string& object) const {
  for (const auto& o : objects_) {
    if (o.name == object) return &o;
  }
  return nullptr;
}

const ArticulationInfo* Catalogue::FindArticulation(const std::string& name) const {
  for (const auto& a : articulations_) {
    if (a.name == name) return &a;
  }
  for (const auto& a : articulations_) {
    if (a.object == name) return &a;
  }
  return nullptr;
}

std::vector<const ArticulationInfo*> Catalogue::ArticulationsOf(const std::string& object) const {
  std::vector<const ArticulationInfo*> out;
  for (const auto& a : articulations_) {
    if (a.object == object) out.push_back(&a);
  }
  return out;
}

std::string Catalogue::ObjectOf(const std::string& name) const {
  if (Find(name)) return name;
  std::string best;
  for (const auto& o : objects_) {
    if (name.rfind(o.name + "_", 0) == 0 && o.name.size() > best.size()) best = o.name;
  }
  return best;
}

std::string Catalogue::CategoryOf(const std::string& object) const {
  const ObjectEntry* o = Find(object);
  if (!o) return "";
  std::string c = kb_.ResolveCategoryPhrase(o->category);
  if (!c.empty()) return c;
  // A category the knowledge base does not know: try its last word ("sensor pad" -> "pad").
  auto words = Words(o->category);
  return words.empty() ? "" : kb_.CategoryOf(words.back());
}

bool Catalogue::Affords(const std::string& object, const std::string& affordance) const {
  const ObjectEntry* o = Find(object);
  if (!o) return false;
  if (kb_.Affords(CategoryOf(object), affordance)) return true;
  // What the catalogue itself declares speaks too: an inside part makes a container, a top
  // part a support, articulations an articulated object.
  auto has_part_word = [&](const std::set<std::string>& words) {
    for (const auto& p : o->parts) {
      for (const auto& w : LocalWords(p)) {
        if (words.count(w)) return true;
      }
    }
    return false;
  };
  if (affordance == "container") return has_part_word(kb_.inside_parts);
  if (affordance == "support") return has_part_word(kb_.top_parts);
  if (affordance == "articulated") return !o->joints.empty();
  return false;
}

bool Catalogue::Is(const std::string& name, const std::string& type) const {
  if (type == "door") {
    const ArticulationInfo* a = nullptr;
    for (const auto& x : articulations_) {
      if (x.name == name) a = &x;
    }
    return a && !Affords(a->object, "actuator");
  }
  const ObjectEntry* o = Find(name);
  if (!o) return false;
  if (type == "thing") return true;
  if (type == "movable") return o->movable;
  if (type == "heavy") return o->movable && Affords(name, "heavy");
  return Affords(name, type);
}

std::vector<std::string> Catalogue::OfType(const std::string& type) const {
  std::vector<std::string> out;
  if (type == "door") {
    for (const auto& a : articulations_) {
      if (Is(a.name, type)) out.push_back(a.name);
    }
    return out;
  }
  for (const auto& o : objects_) {
    if (Is(o.name, type)) out.push_back(o.name);
  }
  return out;
}

std::vector<std::string> Catalogue::LocalWords(const std::string& name) const {
  const std::string object = ObjectOf(name);
  if (object.empty() || object == name) return {};
  return Words(name.substr(object.size() + 1));
}

std::string Catalogue::PartWith(const std::string& object, const std::set<std::string>& words,
                                const std::string& near) const {
  const ObjectEntry* o = Find(object);
  if (!o) return "";
  std::vector<std::string> near_words = near.empty() ? std::vector<std::string>{}
                                                     : LocalWords(near);
  std::string best;
  int best_score = -1;
  for (const auto& p : o->parts) {
    auto local = LocalWords(p);
    if (std::none_of(local.begin(), local.end(), [&](const auto& w) { return words.count(w); })) {
      continue;
    }
    int score = 0;
    for (const auto& w : local) {
      if (kb_.sides.count(w) &&
          std::find(near_words.begin(), near_words.end(), w) != near_words.end()) {
        ++score;
      }
    }
    if (score > best_score) {
      best = p;
      best_score = score;
    }
  }
  return best;
}

std::string Catalogue::HandleOf(const std::string& name) const {
  const std::string object = ObjectOf(name);
  std::string part = PartWith(object, kb_.grasp_parts, name);
  return part.empty() ? object : part;
}

std::string Catalogue::GripOf(const std::string& object, const std::string& near) const {
  const ObjectEntry* o = Find(object);
  if (!o) return object;
  // A near name of another object: compare its side words with the parts'.
  std::string part = PartWith(object, kb_.grasp_parts, near);
  return part.empty() ? object : part;
}

std::string Catalogue::PlaceIn(const std::string& object) const {
  std::string part = PartWith(object, kb_.inside_parts, "");
  return part.empty() ? object : part;
}

std::string Catalogue::PlaceOn(const std::string& object) const {
  std::string part = PartWith(object, kb_.top_parts, "");
  if (part.empty()) part = PartWith(object, kb_.inside_parts, "");
  return part;
}

int Catalogue::Capacity(const std::string& object) const {
  const ObjectEntry* o = Find(object);
  if (!o) return 0;
  std::string text;
  for (const auto& w : Words(o->description)) text += w + " ";
  for (const auto& rule : kb_.capacity) {
    for (const auto& phrase : rule.phrases) {
      std::string p;
      for (const auto& w : Words(phrase)) p += w + " ";
      if (!p.empty() && text.find(p) != std::string::npos) return rule.objects;
    }
  }
  return 0;
}

}  // namespace replan::reasoner
