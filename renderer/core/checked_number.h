// The one checked entry point for numbers that come from outside: command-line flags, scene and
// preset files, importers, remembered settings. A number is finite, inside its setting's range,
// and (when parsed from text) has no trailing junk; anything else is an InputError that names
// where it came from and what was expected.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tfs {

/// A closed or half-open interval of accepted values, with the setting's name for messages.
struct NumberRange {
  double lo;
  double hi;
  bool loOpen = false;  ///< true: lo itself is refused (e.g. a step must be > 0)
  bool hiOpen = false;
  constexpr bool contains(double v) const {
    // NaN fails every comparison: it is never contained.
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
};

/// "[0, 100]", "(0, 10000]": the interval as a message shows it.
std::string rangeText(const NumberRange& r);

/// Throws InputError "WHERE: expected a number in RANGE, got VALUE" unless `v` lies in `r`.
void checkNumber(double v, const std::string& where, const NumberRange& r);

/// Parses all of `text` (no leading or trailing junk, no hex, no "inf"/"nan") as a number in `r`.
double parseNumber(std::string_view text, const std::string& where, const NumberRange& r);

/// Parses `text` as exactly `count` comma-separated numbers, each through parseNumber in `r`.
/// Throws InputError "OPTION: 'TEXT': ..." naming what is wrong.
std::vector<double> parseNumberList(const std::string& text, const std::string& option,
                                    std::size_t count, const NumberRange& r);

/// Parses all of `text` as an integer in [lo, hi] (no wrap-around: 4294967296 is out of range).
long long parseInteger(std::string_view text, const std::string& where, long long lo, long long hi);

}  // namespace tfs
