// facet::Error — the one exception facet throws for bad input: it names the thing at fault (a
// file, a flag) and the problem, so the CLI can print one clear line and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace facet {

class Error : public std::runtime_error {
  public:
    Error(std::string subject, const std::string& problem)
        : std::runtime_error(subject.empty() ? problem : subject + ": " + problem),
          subject_(std::move(subject)) {}

    // The file or flag the problem is about; empty when there is none.
    const std::string& subject() const { return subject_; }

  private:
    std::string subject_;
};

}  // namespace facet
