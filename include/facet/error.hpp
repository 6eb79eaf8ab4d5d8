// facet::Error — the one exception facet throws for bad input: it names the thing at fault and
// the problem, so that a front end can print one clear line and exit non-zero. The subject is a
// file's path, or for a bad option the option's field as RenderOptions spells it
// ("lines.width", "image size"): the library knows no command-line flag, and the command line
// says the flag instead (apps/facet/errors.cpp).
#pragma once

#include <stdexcept>
#include <string>

namespace facet {

class Error : public std::runtime_error {
  public:
    Error(std::string subject, std::string problem)
        : std::runtime_error(subject.empty() ? problem : subject + ": " + problem),
          subject_(std::move(subject)),
          problem_(std::move(problem)) {}

    // The file or option the problem is about; empty when there is none.
    const std::string& subject() const { return subject_; }
    // What is wrong, without the subject.
    const std::string& problem() const { return problem_; }

  private:
    std::string subject_;
    std::string problem_;
};

}  // namespace facet
