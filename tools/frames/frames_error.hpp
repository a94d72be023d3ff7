#pragma once

#include <stdexcept>

namespace talon::frames {

/// A frames sidecar or a frame record that cannot be read: missing, truncated, not JPEG, a
/// record without the fields it needs. The message names the file and is ready for the user.
class FramesError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace talon::frames
