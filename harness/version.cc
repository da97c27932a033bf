#include "harness/version.h"

namespace salsa::harness {

const char* Version() {
  return SALSA_VERSION;
}

}  // namespace salsa::harness
