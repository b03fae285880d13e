#include "lodkit/status.h"

namespace lodkit {

const char* statusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::Ok: return "ok";
    case StatusCode::InvalidArgument: return "invalid argument";
    case StatusCode::SizeMismatch: return "size mismatch";
    case StatusCode::IndexOutOfRange: return "index out of range";
    case StatusCode::NonFinite: return "non-finite value";
    case StatusCode::TooManyAttributes: return "too many attributes";
    case StatusCode::Cancelled: return "cancelled";
    case StatusCode::EmptyMesh: return "empty mesh";
  }
  return "unknown";
}

}  // namespace lodkit
