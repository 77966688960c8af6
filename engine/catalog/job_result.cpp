#include "engine/catalog/job_result.hpp"

namespace isac::algorithms {

const char* to_string(JobStatus s) {
  switch (s) {
    case JobStatus::ok:
      return "ok";
    case JobStatus::crb_unmet:
      return "crb_unmet";
    case JobStatus::violated:
      return "violated";
    case JobStatus::failed:
      return "failed";
  }
  return "unknown";
}

}  // namespace isac::algorithms
