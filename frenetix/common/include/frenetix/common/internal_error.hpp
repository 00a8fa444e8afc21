#pragma once

#include <stdexcept>
#include <string>

namespace frenetix {

/// A failed invariant or a configuration combination the code does not support: a bug or a
/// limit of frenetix, not bad input. The command line exits with its own code for it (3) and
/// `frenetix batch` reports such rows as internal_error, so they are never mistaken for a
/// broken scenario.
class InternalError : public std::logic_error {
  public:
    explicit InternalError(const std::string& what) : std::logic_error(what) {}
};

}  // namespace frenetix
