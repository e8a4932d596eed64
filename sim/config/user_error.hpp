#pragma once

#include <stdexcept>

namespace icosa::sim::config {

// What a user can get wrong: a file, a flag, a name, a bag, security files. what() is one
// line a person can act on; the CLI prints it and exits with its usage-error status. Every
// such error type derives from this, so one catch site serves them all.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A UserError of its own type, for callers that catch just that kind; one line declares it:
//   using BagError = UserErrorKind<struct BagErrorTag>;
template <class Tag>
class UserErrorKind : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace icosa::sim::config
