// Exceptions for setup failures: one base, so callers can report any of them the same way.
// Programmer errors are assertions, not exceptions. A render may throw (a shader variant that does
// not build, a step below the smallest): the GUI catches it around each frame and shows it.
#pragma once

#include <stdexcept>
#include <string>

namespace tfs {

/// Base of every setup failure (context creation, shader build, volume or preset load).
/// The message names the file or object and the problem.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input from the user: a file that cannot be read or parsed, an invalid option value.
/// The CLI maps it to exit code 2.
class InputError : public Error {
 public:
  using Error::Error;
};

/// No usable OpenGL 4.5 context could be created; the message says what was tried. CLI exit code 3.
class GlUnavailableError : public Error {
 public:
  using Error::Error;
};

/// A GL object failed to build (shader compile or link, incomplete framebuffer), with the info log.
class GlError : public Error {
 public:
  using Error::Error;
};

}  // namespace tfs
