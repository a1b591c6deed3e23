#include "render/hershey.hpp"

#include <array>
#include <cstdint>

namespace walklab::render {
namespace {

// One code point from `s` at `i` (advanced past it), or -1 for a byte that starts none.
std::int32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  const int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
  if (length == 0 || i + length > s.size()) {
    ++i;
    return -1;
  }
  std::int32_t code = length == 1 ? lead : lead & (0x7F >> length);
  for (int k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) {
      ++i;
      return -1;
    }
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  i += length;
  return code;
}

// U+00C0 to U+00FF, letter by letter ('?' where there is no plain one).
constexpr std::string_view kLatin1Letters = "AAAAAAACEEEEIIIIDNOOOOOxOUUUUYTsaaaaaaaceeeeiiiidnooooo/ouuuuyty";

// The Greek letters by their English names (U+0391 to U+03C9; none for the gaps).
constexpr std::array<std::string_view, 25> kGreek = {
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
    "nu",    "xi",   "omicron", "pi", "rho", "sigma", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega"};

std::string_view spelt(std::int32_t code) {
  switch (code) {
    case 0x00A0: return " ";    // no-break space
    case 0x00B7: return "-";    // middle dot, between phrases
    case 0x00D7: return "x";    // multiplication sign
    case 0x00B0: return " deg";
    case 0x00B1: return "+/-";
    case 0x00B2: return "2";
    case 0x00B3: return "3";
    case 0x2010: case 0x2011: case 0x2012: case 0x2013: case 0x2014: case 0x2212: return "-";
    case 0x2018: case 0x2019: case 0x2032: return "'";
    case 0x201C: case 0x201D: case 0x2033: return "\"";
    case 0x2026: return "...";
    case 0x2192: return "->";
    case 0x2190: return "<-";
    case 0x207A: return "+";    // superscript plus (W⁺)
    case 0x207B: return "-";
    case 0x2248: return "~";
    case 0x2264: return "<=";
    case 0x2265: return ">=";
    default: return {};
  }
}

}  // namespace

std::string hershey_text(std::string_view utf8) {
  std::string out;
  out.reserve(utf8.size());
  for (std::size_t i = 0; i < utf8.size();) {
    const std::int32_t code = next_code_point(utf8, i);
    if (code >= 0 && code < 0x80) {
      out += static_cast<char>(code);
    } else if (const std::string_view word = spelt(code); !word.empty()) {
      out += word;
    } else if (code >= 0xC0 && code <= 0xFF && kLatin1Letters[code - 0xC0] != '?') {
      out += kLatin1Letters[code - 0xC0];
    } else if (code >= 0x03B1 && code <= 0x03C9) {
      out += kGreek[code - 0x03B1];
    } else if (code >= 0x0391 && code <= 0x03A9 && code != 0x03A2) {
      std::string name(kGreek[code - 0x0391]);
      name[0] = static_cast<char>(name[0] - 'a' + 'A');
      out += name;
    } else {
      out += '?';
    }
  }
  return out;
}

}  // namespace walklab::render
