#include "io/json_fields.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace walklab::io {

Json read_json_file(const std::filesystem::path& path, std::size_t max_bytes) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(name + ": no such file");
  if (std::filesystem::is_directory(status)) throw InputError(name + ": is a folder, expected a file");
  if (!std::filesystem::is_regular_file(status)) throw InputError(name + ": not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(name + ": cannot read size: " + ec.message());
  if (size > max_bytes)
    throw InputError(name + ": file is " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_bytes) + " allowed");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open (permission denied?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(name + ": file is empty");
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    std::string what = e.what();
    const auto at = what.find("parse error");
    throw InputError(name + ": not valid JSON: " + (at == std::string::npos ? what : what.substr(at)));
  }
}

void write_json_file_atomically(const std::filesystem::path& path, const Json& value) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  std::error_code ec;
  // A folder of the name (say `--out runs/x`) is no file to replace: said before anything is
  // written beside it.
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, not a file");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string() + ": cannot write");
    out << value.dump(2) << '\n';
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary, ec);
      throw InputError(path.string() + ": write failed (disk full?)");
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(temporary, ec);  // nothing half made stays behind
    throw InputError(path.string() + ": cannot move into place: " + why);
  }
}

Field Field::operator[](const std::string& key) const {
  if (!value_.is_object()) fail("expected an object");
  const auto it = value_.find(key);
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (it == value_.end()) throw InputError(describe_input_problem(file_, child, "missing"));
  return Field(*it, file_, child);
}

Field Field::operator[](std::size_t i) const {
  if (!value_.is_array()) fail("expected an array");
  if (i >= value_.size()) fail("has no element " + std::to_string(i));
  return Field(value_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::size_t Field::array_size(std::size_t expected) const {
  if (!value_.is_array()) fail("expected an array");
  if (expected != std::numeric_limits<std::size_t>::max() && value_.size() != expected)
    fail("expected " + std::to_string(expected) + " elements, found " + std::to_string(value_.size()));
  return value_.size();
}

double Field::number(double lo, double hi) const {
  if (!value_.is_number()) {
    if (value_.is_string()) {
      const std::string s = value_.get<std::string>();
      if (s == "NaN" || s == "nan" || s == "Infinity" || s == "inf" || s == "-inf")
        fail("must be a finite number, found " + s);
    }
    fail(std::string("expected a number, found ") + value_.type_name());
  }
  const double v = value_.get<double>();
  if (!std::isfinite(v)) fail("must be a finite number");
  if (v < lo || v > hi) {
    std::ostringstream range;
    range << v << " is outside [" << lo << ", " << hi << "]";
    fail(range.str());
  }
  return v;
}

double Field::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("must be positive, found " + value_.dump());
  return v;
}

long long Field::integer(long long lo, long long hi) const {
  if (!value_.is_number_integer()) fail(std::string("expected an integer, found ") + value_.dump());
  const long long v = value_.get<long long>();
  if (v < lo || v > hi)
    fail(std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

bool Field::boolean() const {
  if (!value_.is_boolean()) fail(std::string("expected true or false, found ") + value_.type_name());
  return value_.get<bool>();
}

std::string Field::string() const {
  if (!value_.is_string()) fail(std::string("expected a string, found ") + value_.type_name());
  return value_.get<std::string>();
}

void Field::only_keys(std::initializer_list<const char*> allowed) const {
  if (!value_.is_object()) fail("expected an object");
  for (const auto& [key, _] : value_.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw InputError(describe_input_problem(file_, path_.empty() ? key : path_ + "." + key,
                                              "unknown field (expected one of: " + list + ")"));
    }
  }
}

}  // namespace walklab::io
