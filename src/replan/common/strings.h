// Small string helpers shared by the loaders and the reward-program validator.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace replan {

// Levenshtein edit distance between two strings.
int EditDistance(std::string_view a, std::string_view b);

// The up to `count` candidates closest to `name` (by edit distance, then substring match).
std::vector<std::string> ClosestNames(std::string_view name, const std::vector<std::string>& candidates,
                                      int count = 3);

// The non-empty items of a comma-separated list: "a,,b" -> a, b.
std::vector<std::string> SplitCommaList(const std::string& text);

// `text` safe to quote in a message on one line: control characters become \n, \t, \r or
// \xNN, bytes that are not valid UTF-8 become \xNN; valid UTF-8 is kept as it is.
std::string Printable(std::string_view text);

// `text` as valid UTF-8 for a terminal or a log, keeping its line breaks and tabs: other control
// characters become \xNN, bytes that are not valid UTF-8 become U+FFFD.
std::string ValidUtf8(std::string_view text);

// Whether `text` is valid UTF-8.
bool IsValidUtf8(std::string_view text);

// "a, b, c" from a list.
std::string JoinNames(const std::vector<std::string>& names, std::string_view sep = ", ");

}  // namespace replan
