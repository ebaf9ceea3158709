// One convention for the option enums of the core (Laplacian kind, relax solver, transfer method,
// shape alignment): parse_<enum>(name, where) throws sk::Error naming `where` and the accepted
// names; <enum>_name(value) gives the name back. Both read one table per enum.
#pragma once
#include <span>
#include <string>

#include "core/base/error.h"

namespace sk {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// Inputs: a name, the enum's table, what the enum is called in messages ("transfer method"), and
// `where` (the option or file named by the error). Output: the value whose name matches.
template <class E>
E parse_enum(const std::string& name, std::span<const EnumName<E>> table, const char* what,
             const std::string& where) {
  std::string expected;
  for (size_t i = 0; i < table.size(); ++i) {
    if (name == table[i].name) return table[i].value;
    expected += (i == 0 ? "" : i + 1 == table.size() ? " or " : ", ") + std::string(table[i].name);
  }
  throw Error(where, "unknown " + std::string(what) + " '" + name + "' (expected " + expected + ")");
}

template <class E>
const char* enum_name(E value, std::span<const EnumName<E>> table) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  return "?";
}

}  // namespace sk
