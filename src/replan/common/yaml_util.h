// Helpers shared by the loaders of human-written YAML files (catalogues, task files).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace replan {

// Parses a YAML file; a syntax error is an InputError "<display>:<line>: <message>".
YAML::Node LoadYamlFile(const std::filesystem::path& path, const std::string& display);

// The first key of `map` that is not in `valid`, with its node (for its line).
std::optional<std::pair<std::string, YAML::Node>> FindUnknownKey(
    const YAML::Node& map, const std::vector<std::string>& valid);

// "unknown key 'x' (did you mean 'y'?); valid keys: a, b".
std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& valid);

// Whether a map entry is absent or written as null (`key:` or `key: ~`).
bool IsAbsent(const YAML::Node& value);

// Checks of one value, each returning what is wrong as "must be ..." or nothing: the loaders
// put their own position (file, line, field) in front of it.
std::optional<std::string> NonEmptyStringProblem(const YAML::Node& value);
std::optional<std::string> NumberProblem(const YAML::Node& value);

// "must be within [lo, hi] <unit>, not <v>" when `v` is outside the closed range (or NaN);
// `lo_open` makes it (lo, hi].
std::optional<std::string> RangeProblem(double v, double lo, double hi, const char* unit,
                                        bool lo_open = false);

// The value as a finite number; call after NumberProblem found nothing.
double AsNumber(const YAML::Node& value);

}  // namespace replan
