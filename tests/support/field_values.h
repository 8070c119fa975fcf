// Every field of a settings struct set away from its default, walking the field table: the
// round-trip tests use it so that a setting added to the table is covered without a new line.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "renderer/render/setting_fields.h"

namespace tfs::test {

/// A valid value of `f` other than `current` (which is the default).
inline FieldValue otherValue(const FieldInfo& f, const FieldValue& current) {
  const NumberRange& r = f.range;
  auto otherNumber = [&r](double d, double salt) {
    for (double c : {d * 1.5 + salt, d * 0.5 + salt * 0.1, (r.lo + r.hi) * 0.5, r.lo + salt}) {
      if (r.contains(c) && c != d) {
        return c;
      }
    }
    return d;
  };
  switch (f.type) {
    case FieldType::Number: {
      const double* d = std::get_if<double>(&current);
      return otherNumber(d != nullptr ? *d : 1.0, 0.25);
    }
    case FieldType::Integer: {
      const long long i = std::get<long long>(current);
      return r.contains(static_cast<double>(i * 2)) ? i * 2 : static_cast<long long>(r.lo);
    }
    case FieldType::Switch:
      return !std::get<bool>(current);
    case FieldType::Choice: {
      const auto& name = std::get<std::string>(current);
      return name == f.names[0] ? f.names[1] : f.names[0];
    }
    case FieldType::Numbers: {
      std::vector<double> list(f.count);
      const auto* old = std::get_if<std::vector<double>>(&current);
      for (std::size_t k = 0; k < f.count; ++k) {
        list[k] = otherNumber(old != nullptr ? (*old)[k] : 0.0, 0.125 * static_cast<double>(k + 1));
      }
      return list;
    }
    case FieldType::Box:
      return std::vector<double>{1, 9, 2, 8, 3, 7};
    case FieldType::Light:
      return std::string("world:1,-2,0.5");
  }
  return current;
}

/// `T{}` with every field of `fields` changed.
template <typename T>
T awayFromDefaults(std::span<const Field<T>> fields) {
  T s{};
  for (const auto& f : fields) {
    f.set(s, otherValue(f, f.get(s)));
  }
  return s;
}

}  // namespace tfs::test
