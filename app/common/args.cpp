#include "app/common/args.h"

#include <charconv>
#include <cmath>

namespace sk::cli {

Args::Args(std::vector<std::string> argv) : argv_(std::move(argv)), used_(argv_.size(), false) {}

bool Args::help_requested() const {
  for (const auto& a : argv_)
    if (a == "--help" || a == "-h") return true;
  return false;
}

std::vector<std::string> Args::values(const std::string& name) {
  std::vector<std::string> found;
  const std::string with_equals = name + "=";
  for (size_t i = 0; i < argv_.size(); ++i) {
    if (used_[i]) continue;
    if (argv_[i] == name) {
      if (i + 1 >= argv_.size()) throw UsageError(name + " needs a value");
      used_[i] = used_[i + 1] = true;
      found.push_back(argv_[i + 1]);
      ++i;
    } else if (argv_[i].rfind(with_equals, 0) == 0) {
      used_[i] = true;
      found.push_back(argv_[i].substr(with_equals.size()));
    }
  }
  return found;
}

std::optional<std::string> Args::value(const std::string& name) {
  auto all = values(name);
  if (all.size() > 1) throw UsageError(name + " given more than once");
  if (all.empty()) return std::nullopt;
  return all.front();
}

std::string Args::required(const std::string& name) {
  auto v = value(name);
  if (!v) throw UsageError("missing " + name);
  return *v;
}

bool Args::flag(const std::string& name) {
  bool found = false;
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i] && argv_[i] == name) used_[i] = found = true;
  return found;
}

double Args::number(const std::string& name, double fallback) {
  auto v = value(name);
  if (!v) return fallback;
  double x = 0;
  auto r = std::from_chars(v->data(), v->data() + v->size(), x);
  if (r.ec != std::errc() || r.ptr != v->data() + v->size() || !std::isfinite(x))
    throw UsageError(name + " expects a number, got '" + *v + "'");
  return x;
}

int Args::integer(const std::string& name, int fallback) {
  auto v = value(name);
  if (!v) return fallback;
  int x = 0;
  auto r = std::from_chars(v->data(), v->data() + v->size(), x);
  if (r.ec != std::errc() || r.ptr != v->data() + v->size())
    throw UsageError(name + " expects a whole number, got '" + *v + "'");
  return x;
}

std::vector<std::string> Args::positionals() {
  std::vector<std::string> found;
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i] && (argv_[i].empty() || argv_[i][0] != '-' || argv_[i] == "-")) {
      used_[i] = true;
      found.push_back(argv_[i]);
    }
  return found;
}

void Args::finish() const {
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i] && argv_[i] != "--help" && argv_[i] != "-h")
      throw UsageError("unexpected argument '" + argv_[i] + "'");
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= list.size()) {
    size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    if (end > start) parts.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

}  // namespace sk::cli
