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

}  // namespace replan
