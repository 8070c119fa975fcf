// The one escaper for everything the ParaView exporter writes into a pvpython script: strings
// (paths, glob patterns, names) only ever as Python string literals, numbers only when finite.
// Nothing from the input ever stands in a comment or in code outside a literal.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tfs {

/// A Python 3 str literal, in single quotes and pure printable ASCII, that evaluates to the
/// text `bytes` names: quotes, backslashes and control bytes escaped (\n, \r, \t, \xNN);
/// valid UTF-8 beyond ASCII as \uXXXX / \UXXXXXXXX; a byte that is not UTF-8 as \udcNN, the
/// code point os.fsdecode gives it, so that open() reaches the same file name.
std::string pyStr(std::string_view bytes);

/// A finite number as a Python float literal (17 significant digits). Throws InputError
/// naming `what` for NaN or infinity, which must never reach a script.
std::string pyNum(double v, const std::string& what);

/// [a, b, c] of pyNum.
std::string pyList(const std::vector<double>& v, const std::string& what);

/// The text a literal of pyStr evaluates to, as bytes (the inverse; for tests and the fuzzer).
/// Returns false when `literal` is not one pyStr writes.
bool pyStrDecode(std::string_view literal, std::string& bytes);

}  // namespace tfs
