#include "renderer/core/checked_number.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

#include "renderer/core/error.h"

namespace tfs {

namespace {
std::string shown(std::string_view text) {
  std::string s(text.substr(0, 40));
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
      c = '?';
    }
  }
  return "'" + s + (text.size() > 40 ? "...'" : "'");
}
}  // namespace

std::string rangeText(const NumberRange& r) {
  std::ostringstream out;
  out.precision(6);
  out << (r.loOpen ? "(" : "[") << r.lo << ", " << r.hi << (r.hiOpen ? ")" : "]");
  return out.str();
}

void checkNumber(double v, const std::string& where, const NumberRange& r) {
  if (!r.contains(v)) {
    std::ostringstream got;
    got.precision(8);
    got << v;
    throw InputError(where + ": expected a number in " + rangeText(r) + ", got " + got.str());
  }
}

double parseNumber(std::string_view text, const std::string& where, const NumberRange& r) {
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  // from_chars takes no leading '+' and no white space; "inf" and "nan" parse but are refused
  // below by the range test, so every way a number can be wrong ends in the same message.
  if (b != e && *b == '+') {
    ++b;
  }
  const auto [p, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || p != e) {
    throw InputError(where + ": " + shown(text) + " is not a number (expected one in " +
                     rangeText(r) + ")");
  }
  checkNumber(v, where, r);
  return v;
}

long long parseInteger(std::string_view text, const std::string& where, long long lo,
                       long long hi) {
  long long v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') {
    ++b;
  }
  const auto [p, ec] = std::from_chars(b, e, v);
  const std::string expected =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (text.empty() || p != e || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    throw InputError(where + ": " + shown(text) + " is not " + expected);
  }
  if (ec == std::errc::result_out_of_range || v < lo || v > hi) {
    throw InputError(where + ": expected " + expected + ", got " + shown(text));
  }
  return v;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option,
                                    std::size_t count, const NumberRange& r) {
  const std::string where = option + ": '" + text + "'";
  std::vector<double> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    out.push_back(parseNumber(item, where, r));
  }
  if (out.size() != count || (!text.empty() && text.back() == ',')) {
    throw InputError(where + ": expected " + std::to_string(count) + " comma-separated numbers");
  }
  return out;
}

}  // namespace tfs
