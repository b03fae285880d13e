// lodkit/status.h — how every core entry point reports failure (no exceptions cross the core).
#pragma once

#include <string>

namespace lodkit {

enum class StatusCode {
  Ok = 0,
  InvalidArgument,   // a null pointer where data is required, an option out of range
  SizeMismatch,      // array lengths that disagree (index count not a multiple of 3, ...)
  IndexOutOfRange,   // a face corner names a vertex that does not exist
  NonFinite,         // NaN or infinity in positions or attributes
  TooManyAttributes, // more attribute floats than the selected metric supports
  Cancelled,         // the progress callback asked to stop; the mesh is left valid
  EmptyMesh,         // nothing left to work on (every face degenerate, say)
};

// A status names what went wrong and where, in words a user can act on
// ("indices[417] = 9001 but there are 9000 vertices").
struct Status {
  StatusCode code = StatusCode::Ok;
  std::string message;

  bool ok() const { return code == StatusCode::Ok; }
  static Status success() { return {}; }
  static Status failure(StatusCode code, std::string message) { return {code, std::move(message)}; }
};

const char* statusCodeName(StatusCode code);

}  // namespace lodkit
