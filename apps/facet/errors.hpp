// The library's errors in the command line's words: an option the library names by its field
// ("lines.width") is named by the flag that sets it ("--line-width").
#pragma once

#include <string>

#include <facet/error.hpp>

namespace facet::cli {

// "SUBJECT: PROBLEM", with an option field's flag for its subject.
std::string describe(const Error& error);

}  // namespace facet::cli
