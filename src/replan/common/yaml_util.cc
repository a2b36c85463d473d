#include "replan/common/yaml_util.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "replan/common/error.h"
#include "replan/common/strings.h"

namespace replan {

YAML::Node LoadYamlFile(const std::filesystem::path& path, const std::string& display) {
  try {
    return YAML::LoadFile(path.string());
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
  return fmt::format("must be a number, not '{}'",
                     Printable(value.IsScalar() ? value.Scalar() : YAML::Dump(value)));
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
