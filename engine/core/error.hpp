#pragma once
// The second of WalkLab's three kinds of failure (DESIGN.md): bad input. A bug is an assertion;
// a diverging simulation is a state flag; a bad file or flag is an InputError whose message is
// one line naming the file, the field and the problem, shown to the user as it is.
#include <stdexcept>
#include <string>

namespace walklab {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file: field: problem", leaving out empty parts.
inline std::string describe_input_problem(const std::string& file, const std::string& field,
                                          const std::string& problem) {
  std::string message;
  if (!file.empty()) message += file + ": ";
  if (!field.empty()) message += field + ": ";
  return message + problem;
}

}  // namespace walklab
