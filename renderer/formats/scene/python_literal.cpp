#include "renderer/formats/scene/python_literal.h"

#include <cmath>
#include <cstdio>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"

namespace tfs {

namespace {
void hex(std::string& out, const char* prefix, std::uint32_t v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%0*x", digits, v);
  out += prefix;
  out += buf;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  return -1;
}

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}
}  // namespace

std::string pyStr(std::string_view s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = detail::utf8SequenceAt(s, i);
    if (n == 0) {
      hex(out, "\\udc", static_cast<unsigned char>(s[i]), 2);  // surrogateescape, as fsdecode
      ++i;
      continue;
    }
    const std::uint32_t cp = detail::utf8CodePoint(s, i, n);
    i += n;
    if (cp == '\\' || cp == '\'') {
      out += '\\';
      out += static_cast<char>(cp);
    } else if (cp == '\n') {
      out += "\\n";
    } else if (cp == '\r') {
      out += "\\r";
    } else if (cp == '\t') {
      out += "\\t";
    } else if (cp >= 0x20 && cp < 0x7f) {
      out += static_cast<char>(cp);
    } else if (cp < 0x100) {
      hex(out, "\\x", cp, 2);
    } else if (cp < 0x10000) {
      hex(out, "\\u", cp, 4);
    } else {
      hex(out, "\\U", cp, 8);
    }
  }
  return out + "'";
}

bool pyStrDecode(std::string_view lit, std::string& bytes) {
  bytes.clear();
  if (lit.size() < 2 || lit.front() != '\'' || lit.back() != '\'') {
    return false;
  }
  const std::string_view body = lit.substr(1, lit.size() - 2);
  for (std::size_t i = 0; i < body.size(); ++i) {
    const char c = body[i];
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'' || u < 0x20 || u >= 0x7f) {
      return false;
    }
    if (c != '\\') {
      bytes += c;
      continue;
    }
    if (++i >= body.size()) {
      return false;
    }
    const char e = body[i];
    if (e == '\\' || e == '\'') {
      bytes += e;
      continue;
    }
    if (e == 'n' || e == 'r' || e == 't') {
      bytes += e == 'n' ? '\n' : e == 'r' ? '\r' : '\t';
      continue;
    }
    const std::size_t digits = e == 'x' ? 2 : e == 'u' ? 4 : e == 'U' ? 8 : 0;
    if (digits == 0 || i + digits >= body.size()) {
      return false;
    }
    std::uint32_t v = 0;
    for (std::size_t k = 1; k <= digits; ++k) {
      const int d = hexDigit(body[i + k]);
      if (d < 0) {
        return false;
      }
      v = v * 16 + static_cast<std::uint32_t>(d);
    }
    i += digits;
    if (v >= 0xDC80 && v <= 0xDCFF) {
      bytes += static_cast<char>(v - 0xDC00);  // a byte that was not UTF-8
    } else if ((v >= 0xD800 && v <= 0xDFFF) || v > 0x10FFFF) {
      return false;
    } else {
      appendUtf8(bytes, v);
    }
  }
  return true;
}

std::string pyNum(double v, const std::string& what) {
  if (!std::isfinite(v)) {
    throw InputError("export-paraview: " + what + " is not a finite number");
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) {
    s += ".0";  // a float literal, never an int
  }
  return s;
}

std::string pyList(const std::vector<double>& v, const std::string& what) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    out += (i ? ", " : "") + pyNum(v[i], what);
  }
  return out + "]";
}

}  // namespace tfs
