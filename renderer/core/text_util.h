// Small text helpers shared by the file readers of renderer/ and the file dialog of ui/.
#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace tfs::detail {

/// `s` in lower case (ASCII).
inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The file name's extension in lower case, with the dot; ".nii.gz" style double extensions
/// count as one when the last is ".gz".
inline std::string lowerExtension(const std::string& path) {
  const std::filesystem::path p(path);
  std::string ext = lower(p.extension().string());
  if (ext == ".gz") {
    ext = lower(p.stem().extension().string()) + ext;
  }
  return ext;
}

/// `v` as a short human-readable number ("1.5", "1e+400" never: "inf"), for messages.
inline std::string numberText(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

/// The white-space separated words of `s`.
inline std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) {
    out.push_back(w);
  }
  return out;
}

/// `s` without leading and trailing white space.
inline std::string trim(std::string_view s) {
  std::size_t a = 0;
  std::size_t b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) {
    ++a;
  }
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) {
    --b;
  }
  return std::string(s.substr(a, b - a));
}

/// Names compared with their runs of digits as numbers ("s2" before "s10", "a07" = "a7" then
/// by text): how folders of slices and of time steps are ordered.
inline bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i;
      std::size_t je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) {
        ++ie;
      }
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) {
        ++je;
      }
      const std::string na = a.substr(i, ie - i);
      const std::string nb = b.substr(j, je - j);
      const std::string ta = na.substr(std::min(na.find_first_not_of('0'), na.size()));
      const std::string tb = nb.substr(std::min(nb.find_first_not_of('0'), nb.size()));
      if (ta.size() != tb.size()) {
        return ta.size() < tb.size();
      }
      if (ta != tb) {
        return ta < tb;
      }
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) {
        return a[i] < b[j];
      }
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

/// Parses all of `s` as an integer; false on anything else (no partial parses).
inline bool parseLongLong(const std::string& s, long long& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e;
}

/// Parses all of `s` as a double; false on anything else (no partial parses).
inline bool parseDouble(const std::string& s, double& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e;
}

/// Length of the valid UTF-8 sequence at s[i] (1..4), or 0 when the bytes there are not one
/// (overlong forms, surrogates and code points past U+10FFFF are not valid).
inline std::size_t utf8SequenceAt(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) {
    return 1;
  }
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
    cp = c & 0x1Fu;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    cp = c & 0x0Fu;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > s.size()) {
    return 0;
  }
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0u) != 0x80u) {
      return 0;
    }
    cp = (cp << 6) | (b(k) & 0x3Fu);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) {
    return 0;
  }
  return n;
}

/// The code point of the valid sequence of `n` bytes at s[i].
inline std::uint32_t utf8CodePoint(std::string_view s, std::size_t i, std::size_t n) {
  const auto c = static_cast<unsigned char>(s[i]);
  if (n == 1) {
    return c;
  }
  std::uint32_t cp = c & (n == 2 ? 0x1Fu : n == 3 ? 0x0Fu : 0x07u);
  for (std::size_t k = 1; k < n; ++k) {
    cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3Fu);
  }
  return cp;
}

/// First code point of the private-use block that carries bytes which are not UTF-8 (below).
inline constexpr std::uint32_t kByteCarrier = 0xEF00;

/// `s` as valid UTF-8 for a JSON string, any bytes accepted: file names on Linux are bytes, and
/// JSON holds only Unicode. Valid UTF-8 stays as it is; a byte B that is not part of a valid
/// sequence (a Latin-1 é, 0xE9) becomes the private-use code point U+EF00 + B, which
/// fromJsonSafe turns back into the byte (so a Latin-1 file name survives a scene or the recent
/// list). Names that hold U+EF80..U+EFFF themselves are read back as those bytes.
inline std::string jsonSafe(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8SequenceAt(s, i);
    if (n > 0) {
      out.append(s.substr(i, n));
      i += n;
      continue;
    }
    const std::uint32_t cp = kByteCarrier + static_cast<unsigned char>(s[i]);
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
    ++i;
  }
  return out;
}

/// The bytes jsonSafe wrote `s` for.
inline std::string fromJsonSafe(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8SequenceAt(s, i);
    if (n == 3) {
      const std::uint32_t cp = utf8CodePoint(s, i, n);
      if (cp >= kByteCarrier + 0x80 && cp <= kByteCarrier + 0xFF) {
        out += static_cast<char>(cp - kByteCarrier);
        i += n;
        continue;
      }
    }
    const std::size_t take = n == 0 ? 1 : n;
    out.append(s.substr(i, take));
    i += take;
  }
  return out;
}

}  // namespace tfs::detail
