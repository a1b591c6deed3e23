#pragma once
// Text for a recorded command line (a run's provenance), so that pasting it into a shell makes
// the same run again: numbers that read back as the same doubles, paths that stay one word.
#include <charconv>
#include <string>

namespace walklab {

/// The shortest decimal text that parses back to exactly `value` ("0.5", "1e-05",
/// "0.0015000000000000002"); printf's %g keeps six digits and may not.
inline std::string round_trip_text(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

/// `word` as one POSIX shell word: as it is when it holds only characters no shell treats
/// specially, otherwise in single quotes (a quote inside as '\'').
inline std::string shell_word(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_./+-=:,@%") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace walklab
