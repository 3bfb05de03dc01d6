#include "algorithms/common/version.hpp"

#ifndef FIDSEEK_VERSION
#define FIDSEEK_VERSION "unknown"
#endif

namespace fidseek {

const char* version_string() { return FIDSEEK_VERSION; }

}  // namespace fidseek
