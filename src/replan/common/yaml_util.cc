#include "replan/common/yaml_util.h"

#include <fmt/format.h>

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "replan/common/error.h"
#include "replan/common/strings.h"

namespace replan {

namespace {

// Throws for the first map in `root` (depth first, in file order) that holds a key twice;
// yaml-cpp keeps both and a lookup sees only one. Iterative: nesting depth costs no stack.
// Each list and map is visited once: an alias (*name) is the anchored node itself, and walking
// it again at every use would take exponential time on a few lines of nested aliases. A node is
// known by where its text starts, which no two lists or maps share.
void CheckDuplicateKeys(const YAML::Node& root, const std::string& display) {
  std::vector<YAML::Node> pending{root};
  std::set<int> visited;  // start offsets of the lists and maps already checked
  while (!pending.empty()) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if ((node.IsMap() || node.IsSequence()) && !visited.insert(node.Mark().pos).second) continue;
    std::vector<YAML::Node> children;
    if (node.IsMap()) {
      std::map<std::string, int> lines;  // scalar key -> its first line
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar()) {
          const int line = it->first.Mark().line + 1;
          auto [first, fresh] = lines.emplace(it->first.Scalar(), line);
          if (!fresh) {
            throw InputError(fmt::format("{}:{}: duplicate key '{}' (first on line {})", display,
                                         line, Printable(it->first.Scalar()), first->second));
          }
        }
        children.push_back(it->first);
        children.push_back(it->second);
      }
    } else if (node.IsSequence()) {
      for (const YAML::Node& item : node) children.push_back(item);
    }
    pending.insert(pending.end(), children.rbegin(), children.rend());
  }
}

}  // namespace

YAML::Node LoadYamlFile(const std::filesystem::path& path, const std::string& display) {
  try {
    YAML::Node root = YAML::LoadFile(path.string());
    CheckDuplicateKeys(root, display);
    return root;
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(fmt::format(
        "{}:{}: lists and maps nest too deeply here (the YAML parser stops at about 500 levels)",
        display, e.mark.line + 1));
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}: {}", display, e.mark.line + 1, e.msg));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: {}", display, e.what()));
  }
}

std::optional<std::pair<std::string, YAML::Node>> FindUnknownKey(
    const YAML::Node& map, const std::vector<std::string>& valid) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      return std::make_pair(std::move(key), it->first);
    }
  }
  return std::nullopt;
}

std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& valid) {
  std::vector<std::string> close = ClosestNames(key, valid, 1);
  std::string hint = !close.empty() && EditDistance(key, close[0]) <= 2
                         ? fmt::format(" (did you mean '{}'?)", close[0])
                         : "";
  return fmt::format("unknown key '{}'{}; valid keys: {}", Printable(key), hint,
                     JoinNames(valid));
}

bool IsAbsent(const YAML::Node& value) { return !value.IsDefined() || value.IsNull(); }

std::optional<std::string> NonEmptyStringProblem(const YAML::Node& value) {
  if (value.IsScalar() && !value.Scalar().empty()) return std::nullopt;
  if (value.IsScalar()) return "must be a non-empty string";
  return fmt::format("must be a non-empty string, not a {}", value.IsSequence() ? "list" : "map");
}

namespace {

bool DecodeNumber(const YAML::Node& value, double& out) {
  return value.IsScalar() && YAML::convert<double>::decode(value, out) && std::isfinite(out);
}

}  // namespace

std::optional<std::string> NumberProblem(const YAML::Node& value) {
  double out = 0;
  if (DecodeNumber(value, out)) return std::nullopt;
  // A list or map is named, not printed: through aliases it may stand for a huge text.
  if (value.IsMap()) return "must be a number, not a map";
  if (value.IsSequence()) return "must be a number, not a list";
  if (!value.IsScalar()) return "must be a number, not empty";
  return fmt::format("must be a number, not '{}'", Printable(value.Scalar()));
}

std::optional<std::string> RangeProblem(double v, double lo, double hi, const char* unit,
                                        bool lo_open) {
  const bool inside = (lo_open ? v > lo : v >= lo) && v <= hi;  // false for NaN
  if (inside) return std::nullopt;
  return fmt::format("must be within {}{}, {}] {}, not {}", lo_open ? "(" : "[", lo, hi, unit, v);
}

double AsNumber(const YAML::Node& value) {
  double out = 0;
  DecodeNumber(value, out);
  return out;
}

}  // namespace replan
