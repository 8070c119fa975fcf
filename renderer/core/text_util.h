// Small text helpers shared by the file readers of renderer/ and the file dialog of ui/.
#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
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

}  // namespace tfs::detail
