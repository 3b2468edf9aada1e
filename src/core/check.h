#pragma once

#include <stdexcept>
#include <string>

namespace scout {

/// Thrown when a core invariant or precondition is violated: a bug in the caller (the io layer
/// validates all user input before it reaches the core), never an expected outcome.
class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace scout

/// Always-on check of a core invariant (kept in Release: these guard constructors and setup, not
/// hot loops). Throws scout::InvariantError naming the condition and where it failed.
#define SCOUT_CHECK(condition)                                                               \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      throw ::scout::InvariantError(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                                    ": check failed: " #condition);                          \
    }                                                                                        \
  } while (false)
