#pragma once
/// @file
/// @brief The exceptions every eikon module throws.
///
/// Errors are project-wide (eikon/error.hpp, namespace `eikon`) so that a
/// caller catches one hierarchy whatever module threw; the engine target
/// installs the header because every module depends on the engine. The library reports bad
/// input by throwing, never by printing or exiting; how a solve ended (converged,
/// stopped early, ...) is a status, not an exception.

#include <stdexcept>
#include <string>

namespace eikon {

/// Base of every exception thrown by eikon.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input from the caller: a value out of range, a malformed file, an
/// unknown name. The message names the offending value.
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// A request the machine cannot satisfy, such as a grid larger than memory.
class ResourceError : public Error {
 public:
  using Error::Error;
};

/// Reading or writing a file failed.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace eikon
