#include "engine/io/build_identity.hpp"

namespace isac::io {

std::string BuildIdentity::key() const {
  return version + (dirty ? "-dirty" : "") + " " + compiler + " " + flags;
}

}  // namespace isac::io
