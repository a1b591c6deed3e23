#pragma once
// Reading JSON that people edit by hand: every failure is an InputError naming the file, the
// field (as a dotted path) and the problem.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace walklab::io {

using Json = nlohmann::ordered_json;  // keeps fields in the order written, for people reading files

/// Reads and parses a JSON file; InputError if it is missing, unreadable, not a regular file,
/// larger than `max_bytes`, or not valid JSON.
Json read_json_file(const std::filesystem::path& path, std::size_t max_bytes = 64u << 20);

/// Writes JSON to `path` atomically: to a temporary file beside it, then renamed into place.
void write_json_file_atomically(const std::filesystem::path& path, const Json& value);

/// A view of one JSON value with the file and the path that lead to it.
class Field {
 public:
  Field(const Json& value, std::string file, std::string path = "")
      : value_(value), file_(std::move(file)), path_(std::move(path)) {}

  const Json& json() const { return value_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(describe_input_problem(file_, path_.empty() ? "(top level)" : path_, problem));
  }

  bool has(const std::string& key) const { return value_.is_object() && value_.contains(key); }
  /// The member `key` of this object; fails if this is not an object or has no such member.
  Field operator[](const std::string& key) const;
  /// Element `i` of this array.
  Field operator[](std::size_t i) const;
  /// This array's size; fails if not an array, or if `expected` is given and differs.
  std::size_t array_size(std::size_t expected = std::numeric_limits<std::size_t>::max()) const;

  /// A finite number within [lo, hi].
  double number(double lo = -std::numeric_limits<double>::max(),
                double hi = std::numeric_limits<double>::max()) const;
  /// A number that must be > 0.
  double positive() const;
  /// An integer within [lo, hi].
  long long integer(long long lo = std::numeric_limits<long long>::min(),
                    long long hi = std::numeric_limits<long long>::max()) const;
  bool boolean() const;
  std::string string() const;

  /// Fails if this object has a member not in `allowed` (catches typos such as "stifness").
  void only_keys(std::initializer_list<const char*> allowed) const;

 private:
  const Json& value_;
  std::string file_;
  std::string path_;
};

}  // namespace walklab::io
