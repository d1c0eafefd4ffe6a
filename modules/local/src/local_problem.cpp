#include "lightnav/local/local_problem.h"

namespace lightnav::local {

const char* toString(LocalStatus s) {
  switch (s) {
    case LocalStatus::Ok: return "ok";
    case LocalStatus::Infeasible: return "infeasible";
    case LocalStatus::Failed: return "failed";
  }
  return "failed";
}

}  // namespace lightnav::local
