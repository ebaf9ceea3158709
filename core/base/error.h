// Error type shared by the whole core: every failure names the file (or the part of the input)
// it concerns, so front ends can print one clear line.
#pragma once
#include <stdexcept>
#include <string>

namespace sk {

// A failure about one input or output. `what()` is "<where>: <problem>".
class Error : public std::runtime_error {
 public:
  Error(std::string where, std::string problem)
      : std::runtime_error(where.empty() ? problem : where + ": " + problem),
        where_(std::move(where)),
        problem_(std::move(problem)) {}

  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string where_;
  std::string problem_;
};

}  // namespace sk
